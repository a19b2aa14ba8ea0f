# a -> b -> a.
name: r
links: [a, b]
joints:
  - {name: ab, type: continuous, parent: a, child: b}
  - {name: ba, type: continuous, parent: b, child: a}

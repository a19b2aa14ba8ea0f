# A joint from `base` to itself.
name: r
links: [base]
joints:
  - {name: spin, type: continuous, parent: base, child: base}

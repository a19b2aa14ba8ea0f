# Three joints that follow each other in a ring.
name: r
links: [palm, a, b, c]
joints:
  - {name: ja, type: continuous, parent: palm, child: a, mimic: {joint: jc}}
  - {name: jb, type: continuous, parent: palm, child: b, mimic: {joint: ja}}
  - {name: jc, type: continuous, parent: palm, child: c, mimic: {joint: jb}}

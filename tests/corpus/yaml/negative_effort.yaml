# An effort limit below zero.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper
    limits: {lower: -1, upper: 1, effort: -5}

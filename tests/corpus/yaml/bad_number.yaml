# `abc` is not a number.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper
    limits: {lower: -1, upper: abc}

# An axis with two components.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: base
    child: upper
    axis: [0, 1]

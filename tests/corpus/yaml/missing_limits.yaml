# A revolute joint without limits.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper

# A joint name must be a string, not a list.
name: r
links: [base, upper]
joints:
  - name: [shoulder]
    type: continuous
    parent: base
    child: upper

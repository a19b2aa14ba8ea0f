# A joint without `child`.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: base

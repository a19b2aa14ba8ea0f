# The parent `bse` is a typo of `base`.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: bse
    child: upper

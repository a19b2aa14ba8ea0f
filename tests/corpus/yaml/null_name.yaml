# `null` where a name belongs.
name: r
links: [base, upper]
joints:
  - name: null
    type: continuous
    parent: base
    child: upper

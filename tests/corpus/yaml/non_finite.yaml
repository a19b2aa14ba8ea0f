# .nan in a translation.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: fixed
    parent: base
    child: upper
    origin: {xyz: [0, .nan, 0]}

# `parnet` is a typo of `parent`.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parnet: base
    child: upper

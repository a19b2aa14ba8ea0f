# `ball` is not a joint type.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: ball
    parent: base
    child: upper

# An expression that stops after its operator.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: fixed
    parent: base
    child: upper
    origin: {rpy: [0, 0, pi/]}

# `upper` is listed twice.
name: r
links: [base, upper, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}

# `table` is not connected.
name: r
links: [base, upper, table]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}

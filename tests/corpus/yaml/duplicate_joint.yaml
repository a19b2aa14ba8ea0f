# Two joints called `shoulder`.
name: r
links: [base, upper, fore]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
  - {name: shoulder, type: continuous, parent: upper, child: fore}

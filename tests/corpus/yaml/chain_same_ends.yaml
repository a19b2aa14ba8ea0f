# A default chain that starts and ends at the same link.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
chain: {base: upper, tip: upper}

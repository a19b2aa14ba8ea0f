# The default chain ends at `tool0`, which does not exist.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
chain: {base: base, tip: tool0}

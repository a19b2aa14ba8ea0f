# The chain ends at `tool0`; the tool is called `tcp`.
name: arm
dh:
  convention: standard
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}
  tool: {name: tcp, origin: {xyz: [0, 0, 0.05]}}
chain: {base: base_link, tip: tool0}

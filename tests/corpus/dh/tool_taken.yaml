# The tool frame is named like a link: reported at the tool, not at `convention`.
name: arm
dh:
  convention: standard
  rows:
    - {link: upper, theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}
  tool: {name: upper, origin: {xyz: [0, 0, 0.1]}}

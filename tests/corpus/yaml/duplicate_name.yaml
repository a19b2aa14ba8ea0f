# A frame named like a link.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
frames:
  - {name: upper, link: upper, origin: {xyz: [0.1, 0, 0]}}

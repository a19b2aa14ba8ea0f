# `craig` is not a DH convention name.
name: arm
dh:
  convention: craig
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}

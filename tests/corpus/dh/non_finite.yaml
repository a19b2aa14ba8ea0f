# An infinite link length.
name: arm
dh:
  convention: standard
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}
    - {theta: 0, d: 0, a: .inf, alpha: 0, limits: {lower: -1, upper: 1}}

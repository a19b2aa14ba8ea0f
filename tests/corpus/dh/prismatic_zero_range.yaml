# A prismatic row with a negative velocity limit.
name: arm
dh:
  convention: standard
  rows:
    - {type: prismatic, theta: 0, d: 0, a: 0, alpha: 0, limits: {lower: 0, upper: 1, velocity: -0.5}}

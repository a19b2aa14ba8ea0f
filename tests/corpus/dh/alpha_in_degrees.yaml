# The angles of this file are in radians (no `units`), but `alpha: 90` looks like degrees.
name: arm
dh:
  convention: standard
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 90, limits: {lower: -1, upper: 1}}
    - {theta: 0, d: 0, a: 0.3, alpha: 0, limits: {lower: -1, upper: 1}}

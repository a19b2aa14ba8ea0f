# Inches are not a unit kinc knows.
name: arm
units: {length: in}
dh:
  convention: standard
  rows:
    - {theta: 0, d: 4, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}

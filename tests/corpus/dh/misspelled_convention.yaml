# `standrad` is a typo of `standard`.
name: arm
dh:
  convention: standrad
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}

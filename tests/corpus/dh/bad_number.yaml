# `0.1m` is not a number.
name: arm
dh:
  convention: modified
  rows:
    - theta: 0
      d: 0.1m
      a: 0
      alpha: 0
      limits: {lower: -1, upper: 1}

# Two rows with the same joint name.
name: arm
dh:
  convention: standard
  rows:
    - {joint: j, theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}
    - {joint: j, link: second, theta: 0, d: 0, a: 0.3, alpha: 0, limits: {lower: -1, upper: 1}}

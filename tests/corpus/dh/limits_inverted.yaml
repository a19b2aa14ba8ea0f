# A row whose lower limit is above its upper limit.
name: arm
units: {length: mm, angle: deg}
dh:
  convention: modified
  rows:
    - {theta: 0, d: 100, a: 0, alpha: 0, limits: {lower: 170, upper: -170}}

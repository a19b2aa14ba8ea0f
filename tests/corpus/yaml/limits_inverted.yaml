# lower > upper.
name: r
units: {angle: deg}
links: [base, upper]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper
    limits: {lower: 90, upper: -90}

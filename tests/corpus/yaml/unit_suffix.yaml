# A unit written after a number.
name: r
units: {angle: deg}
links: [base, upper]
joints:
  - name: shoulder
    type: revolute
    parent: base
    child: upper
    limits: {lower: -90deg, upper: 90deg}

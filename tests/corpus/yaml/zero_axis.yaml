# A prismatic joint along the zero vector.
name: r
links: [base, slider]
joints:
  - name: slide
    type: prismatic
    parent: base
    child: slider
    axis: [0, 0, 0]
    limits: {lower: 0, upper: 1}

# A prismatic joint with only an upper limit.
name: r
links: [base, slider]
joints:
  - name: slide
    type: prismatic
    parent: base
    child: slider
    limits: {upper: 0.5}

# `origin` must be a mapping with xyz and rpy.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: base
    child: upper
    origin: 0.5

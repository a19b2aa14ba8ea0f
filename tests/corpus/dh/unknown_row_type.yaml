# A DH row cannot be planar.
name: arm
dh:
  convention: standard
  rows:
    - {type: planar, theta: 0, d: 0.1, a: 0, alpha: 0}

# `alpah` is a typo of `alpha`.
name: arm
dh:
  convention: standard
  rows:
    - {theta: 0, d: 0.1, a: 0, alpah: 0, limits: {lower: -1, upper: 1}}

# The flange is named like a row's link: reported at `flange`, not at `convention`.
name: arm
dh:
  convention: standard
  flange: upper
  rows:
    - {link: upper, theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}

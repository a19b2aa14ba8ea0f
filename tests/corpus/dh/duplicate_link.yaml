# A row whose link is named like the base link.
name: arm
dh:
  convention: standard
  rows:
    - {link: base_link, theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}

# `rows` must be a list of rows.
name: arm
dh:
  convention: standard
  rows: 6

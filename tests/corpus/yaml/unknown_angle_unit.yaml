# `degrees` instead of `deg`.
name: r
units:
  length: mm
  angle: degrees
links: [base]

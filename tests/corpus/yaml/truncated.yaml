# The file stops inside a flow mapping.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, chi
# An axis of length 5: accepted, normalised, with a warning.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: base
    child: upper
    axis: [3, 4, 0]

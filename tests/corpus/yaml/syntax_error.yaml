# An unclosed flow sequence.
name: r
links: [base, upper
joints: []

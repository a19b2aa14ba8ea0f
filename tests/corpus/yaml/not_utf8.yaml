name: r
links: [base, Ã(]

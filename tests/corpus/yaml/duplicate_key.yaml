# `links` is given twice.
name: r
links: [base]
links: [upper]

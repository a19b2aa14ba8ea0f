# `link` is a typo of `links`.
name: r
link: [base]

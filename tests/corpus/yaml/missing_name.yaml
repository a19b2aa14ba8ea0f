# The robot has no `name`.
links: [base]

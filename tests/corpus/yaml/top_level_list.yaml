# The file is a list, not a mapping.
- name: r
- links: [base]

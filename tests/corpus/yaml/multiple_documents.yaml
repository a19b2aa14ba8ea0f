# Two robots in one file.
name: one
links: [a]
---
name: two
links: [b]

name: [r]
links: [a]

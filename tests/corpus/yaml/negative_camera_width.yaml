# A camera with a negative image width.
name: r
links: [base]
cameras:
  - {name: eye, link: base, focal_length: 500, width: -640}

# Centimetres are not a unit kinc knows.
name: r
units: {length: cm, angle: deg}
links: [base]

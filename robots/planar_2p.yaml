# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar Cartesian 2P mechanism: two consecutive prismatic joints (linear slides), q1 along x
# and q2 along y, generating the endpoint position (x, y) = (q1, q2).
# Source: the seed chapter "Kinematic Systems", Section 4.9, Exercise 4(b). The exercise gives
# no numbers; the stroke 0 <= q1, q2 <= 1 m and the endpoint at the second slide's origin are our
# assumptions.
name: planar_2p
links: [base, slide1, slide2]
joints:
  - name: q1  # slide along the base x axis
    type: prismatic
    parent: base
    child: slide1
    axis: [1, 0, 0]
    limits: {lower: 0, upper: 1}
  - name: q2  # slide along the base y axis, carried by the first slide
    type: prismatic
    parent: slide1
    child: slide2
    axis: [0, 1, 0]
    limits: {lower: 0, upper: 1}
frames:
  - {name: tool, link: slide2}  # the endpoint
chain: {base: base, tip: tool}

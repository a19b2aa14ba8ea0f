# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar PR mechanism: a prismatic joint along x (0 <= q1 <= l1) followed by a continuously
# rotating revolute joint about z, and a link of length l2 from the revolute joint to the endpoint.
# Source: the seed chapter "Kinematic Systems", Section 4.9, Exercise 4(c) (range 0 <= q1 <= l1,
# 0 <= q2 < 2 pi). The exercise gives no numbers; l1 = l2 = 1 m and the slide along the base x
# axis are our assumptions.
name: planar_pr
links: [base, carriage, link2]
joints:
  - name: q1  # the slide, 0 <= q1 <= l1 = 1 m
    type: prismatic
    parent: base
    child: carriage
    axis: [1, 0, 0]
    limits: {lower: 0, upper: 1}
  - name: q2  # the revolute joint on the carriage, continuous
    type: continuous
    parent: carriage
    child: link2
    axis: [0, 0, 1]
frames:
  - {name: tool, link: link2, origin: {xyz: [1, 0, 0]}}  # the endpoint, l2 = 1 m from q2
chain: {base: base, tip: tool}

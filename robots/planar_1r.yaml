# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar 1R mechanism: one revolute joint about z and one link of length l = 1 m.
# Source: the seed chapter "Kinematic Systems", Section 4.9, Exercise 4(a) (control input
# q = theta maps the mechanism to the endpoint (x, y)). The exercise draws the mechanism without
# numbers; l = 1 m and an unbounded (continuous) joint are our assumptions, matching the
# chapter's l1 = l2 = 1 m arms.
name: planar_1r
links: [base, link1]
joints:
  - name: joint1  # theta
    type: continuous
    parent: base
    child: link1
    axis: [0, 0, 1]
frames:
  - {name: tool, link: link1, origin: {xyz: [1, 0, 0]}}  # the endpoint, l from the joint
chain: {base: base, tip: tool}

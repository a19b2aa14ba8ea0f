# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar 2R manipulator: two revolute joints about parallel z axes, l1 = l2 = 1 m.
# Source: the seed chapter "Kinematic Systems", Section 4.4.1, Figure 4.7 and Equation 4.4
# (frame 0 at the shoulder; frame 3 at the endpoint, l2 beyond the elbow). The joints rotate
# continuously, as in Roger-the-Crab's arms (Section 4.2).
name: planar_2r
links: [base, link1, link2]
joints:
  - name: shoulder
    type: continuous
    parent: base
    child: link1
    axis: [0, 0, 1]
  - name: elbow
    type: continuous
    parent: link1
    child: link2
    origin: {xyz: [1, 0, 0]}
    axis: [0, 0, 1]
frames:
  - {name: tool, link: link2, origin: {xyz: [1, 0, 0]}}
chain: {base: base, tip: tool}

# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar 3R manipulator: three revolute joints about parallel z axes, l1 = l2 = l3 = 1 m,
# redundant for endpoint positions in the plane.
# Source: the seed chapter "Kinematic Systems", Section 4.8 (Self-Motion Manifold example,
# Figures 4.24 and 4.25: l1 = l2 = l3 = 1, forward kinematics
# x = l1 c1 + l2 c12 + l3 c123, y = l1 s1 + l2 s12 + l3 s123). Frames follow Figure 4.7 extended
# by one link; the joints rotate continuously (our assumption: the chapter gives no limits).
name: planar_3r
links: [base, link1, link2, link3]
joints:
  - name: joint1  # theta1, at the base
    type: continuous
    parent: base
    child: link1
    axis: [0, 0, 1]
  - name: joint2  # theta2, l1 along link 1
    type: continuous
    parent: link1
    child: link2
    origin: {xyz: [1, 0, 0]}
    axis: [0, 0, 1]
  - name: joint3  # theta3, l2 along link 2
    type: continuous
    parent: link2
    child: link3
    origin: {xyz: [1, 0, 0]}
    axis: [0, 0, 1]
frames:
  - {name: tool, link: link3, origin: {xyz: [1, 0, 0]}}  # the endpoint, l3 along link 3
chain: {base: base, tip: tool}

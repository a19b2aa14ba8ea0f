# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Staubli RX160: 6-axis industrial arm with a spherical wrist (zero pose: arm straight up).
#
# OPW parameters (metres): a1 = 0.15, a2 = 0, b = 0, c1 = 0.55, c2 = 0.825, c3 = 0.625, c4 = 0.11;
# offsets = [0, 0, 0, 0, 0, 0] deg, sign_corrections = [1, 1, 1, 1, 1, 1].
# Source of the parameters: robot-parameters.md, section (a2) (derived from ros-industrial/staubli
# staubli_rx160_support/urdf/rx160.urdf; checked there).
# Reference: Brandstoetter, Angerer, Hofbaur, "An Analytical Solution of the Inverse Kinematics
# Problem of Industrial Serial Manipulators with an Ortho-parallel Basis and a Spherical Wrist",
# Austrian Robotics Workshop 2014; parameter semantics of opw_kinematics
# (q_paper = q * sign - offset).
#
# Written by us in tree form: every joint origin is the displacement between consecutive joint
# axes in the zero pose (q = 0, the ROS-Industrial URDF zero pose), all link frames parallel to
# base_link there, and each axis carries its sign correction, so base_link -> tool0 equals the
# OPW forward kinematics of the parameter set (checked in tests/it/robots.rs). Joints 4 to 6
# sit at the wrist centre; tool0 is the flange (c4 beyond the wrist centre).
# Joint limits and speeds: the ROS-Industrial URDF/xacro, as tabulated in section (a4) of the
# reference (deg, deg/s).
name: rx160
units: {length: m, angle: deg}
links: [base_link, link_1, link_2, link_3, link_4, link_5, link_6, tool0]
joints:
  - name: joint_1  # axis 1: base rotation about the vertical
    type: revolute
    parent: base_link
    child: link_1
    axis: [0, 0, 1]
    limits: {lower: -170, upper: 170, velocity: 165}
  - name: joint_2  # axis 2: shoulder
    type: revolute
    parent: link_1
    child: link_2
    origin: {xyz: [0.15, 0, 0.55]}
    axis: [0, 1, 0]
    limits: {lower: -137.5, upper: 137.5, velocity: 150}
  - name: joint_3  # axis 3: elbow
    type: revolute
    parent: link_2
    child: link_3
    origin: {xyz: [0, 0, 0.825]}
    axis: [0, 1, 0]
    limits: {lower: -150.1, upper: 150.1, velocity: 190}
  - name: joint_4  # axis 4: forearm roll
    type: revolute
    parent: link_3
    child: link_4
    origin: {xyz: [0, 0, 0.625]}
    axis: [0, 0, 1]
    limits: {lower: -269.9, upper: 269.9, velocity: 295}
  - name: joint_5  # axis 5: wrist bend
    type: revolute
    parent: link_4
    child: link_5
    axis: [0, 1, 0]
    limits: {lower: -104.9, upper: 119.7, velocity: 260}
  - name: joint_6  # axis 6: flange roll
    type: revolute
    parent: link_5
    child: link_6
    axis: [0, 0, 1]
    limits: {lower: -269.9, upper: 269.9, velocity: 440}
  - name: joint_6-tool0  # the flange
    type: fixed
    parent: link_6
    child: tool0
    origin: {xyz: [0, 0, 0.11]}
chain: {base: base_link, tip: tool0}

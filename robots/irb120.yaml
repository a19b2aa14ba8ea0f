# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# ABB IRB 120-3/0.58: 6-axis industrial arm with a spherical wrist.
#
# OPW parameters (metres): a1 = 0, a2 = -0.07, b = 0, c1 = 0.29, c2 = 0.27, c3 = 0.302, c4 = 0.072;
# offsets = [0, 0, -90, 0, 0, 0] deg, sign_corrections = [1, 1, 1, 1, 1, 1].
# Source of the parameters: robot-parameters.md, section (a2) (derived from abb_experimental
# abb_irb120_support irb120_3_58_macro.xacro; checked there).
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
name: irb120
units: {length: m, angle: deg}
links: [base_link, link_1, link_2, link_3, link_4, link_5, link_6, tool0]
joints:
  - name: joint_1  # axis 1: base rotation about the vertical
    type: revolute
    parent: base_link
    child: link_1
    axis: [0, 0, 1]
    limits: {lower: -165, upper: 165, velocity: 250}
  - name: joint_2  # axis 2: shoulder
    type: revolute
    parent: link_1
    child: link_2
    origin: {xyz: [0, 0, 0.29]}
    axis: [0, 1, 0]
    limits: {lower: -110, upper: 110, velocity: 250}
  - name: joint_3  # axis 3: elbow
    type: revolute
    parent: link_2
    child: link_3
    origin: {xyz: [0, 0, 0.27]}
    axis: [0, 1, 0]
    limits: {lower: -110, upper: 70, velocity: 250}
  - name: joint_4  # axis 4: forearm roll
    type: revolute
    parent: link_3
    child: link_4
    origin: {xyz: [0.302, 0, 0.07]}
    axis: [1, 0, 0]
    limits: {lower: -160, upper: 160, velocity: 320}
  - name: joint_5  # axis 5: wrist bend
    type: revolute
    parent: link_4
    child: link_5
    axis: [0, 1, 0]
    limits: {lower: -120, upper: 120, velocity: 320}
  - name: joint_6  # axis 6: flange roll
    type: revolute
    parent: link_5
    child: link_6
    axis: [1, 0, 0]
    limits: {lower: -400, upper: 400, velocity: 420}
  - name: joint_6-tool0  # the flange
    type: fixed
    parent: link_6
    child: tool0
    origin: {xyz: [0.072, 0, 0], rpy: [0, 90, 0]}
chain: {base: base_link, tip: tool0}

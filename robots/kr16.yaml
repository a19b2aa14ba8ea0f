# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# KUKA KR 16-2: 6-axis industrial arm with a spherical wrist.
#
# OPW parameters (metres): a1 = 0.26, a2 = 0.035, b = 0, c1 = 0.675, c2 = 0.68, c3 = 0.67, c4 = 0.158;
# offsets = [0, -90, 0, 0, 0, 0] deg, sign_corrections = [-1, 1, 1, -1, 1, -1].
# Source of the parameters: robot-parameters.md, section (a2) (derived from kuka_experimental
# kuka_kr16_support/urdf/kr16_2.urdf; checked there). Note a2 = +0.035, the opposite sign from the
# KR 6 family (pitfall 5 of the reference).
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
# KUKA axes A1, A4 and A6 turn clockwise (negative axes, as in the ROS-Industrial URDFs).
name: kr16
units: {length: m, angle: deg}
links: [base_link, link_1, link_2, link_3, link_4, link_5, link_6, tool0]
joints:
  - name: joint_a1  # axis 1: base rotation about the vertical
    type: revolute
    parent: base_link
    child: link_1
    origin: {xyz: [0, 0, 0.675]}
    axis: [0, 0, -1]
    limits: {lower: -185, upper: 185, velocity: 156}
  - name: joint_a2  # axis 2: shoulder
    type: revolute
    parent: link_1
    child: link_2
    origin: {xyz: [0.26, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -155, upper: 35, velocity: 156}
  - name: joint_a3  # axis 3: elbow
    type: revolute
    parent: link_2
    child: link_3
    origin: {xyz: [0.68, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -130, upper: 154, velocity: 156}
  - name: joint_a4  # axis 4: forearm roll
    type: revolute
    parent: link_3
    child: link_4
    origin: {xyz: [0.67, 0, -0.035]}
    axis: [-1, 0, 0]
    limits: {lower: -350, upper: 350, velocity: 330}
  - name: joint_a5  # axis 5: wrist bend
    type: revolute
    parent: link_4
    child: link_5
    axis: [0, 1, 0]
    limits: {lower: -130, upper: 130, velocity: 330}
  - name: joint_a6  # axis 6: flange roll
    type: revolute
    parent: link_5
    child: link_6
    axis: [-1, 0, 0]
    limits: {lower: -350, upper: 350, velocity: 615}
  - name: joint_a6-tool0  # the flange
    type: fixed
    parent: link_6
    child: tool0
    origin: {xyz: [0.158, 0, 0], rpy: [0, 90, 0]}
chain: {base: base_link, tip: tool0}

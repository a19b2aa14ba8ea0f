# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# KUKA KR 6 R900-2 (KR AGILUS): 6-axis industrial arm with a spherical wrist.
# We chose the R900-2 row of the reference (its OPW set is published by kuka_experimental);
# the R900 sixx variant is kr6r900sixx.yaml.
#
# OPW parameters (metres): a1 = 0.025, a2 = -0.025, b = 0, c1 = 0.4, c2 = 0.455, c3 = 0.42, c4 = 0.09;
# offsets = [0, -90, 0, 0, 0, 0] deg, sign_corrections = [-1, 1, 1, -1, 1, -1].
# Source of the parameters: robot-parameters.md, section (a2) (kuka_experimental
# kuka_kr6_support/config/opw_parameters_kr6r900_2.yaml; checked against kr6r900_2_macro.xacro).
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
name: kr6r900_2
units: {length: m, angle: deg}
links: [base_link, link_1, link_2, link_3, link_4, link_5, link_6, tool0]
joints:
  - name: joint_a1  # axis 1: base rotation about the vertical
    type: revolute
    parent: base_link
    child: link_1
    origin: {xyz: [0, 0, 0.4]}
    axis: [0, 0, -1]
    limits: {lower: -170, upper: 170, velocity: 360}
  - name: joint_a2  # axis 2: shoulder
    type: revolute
    parent: link_1
    child: link_2
    origin: {xyz: [0.025, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -190, upper: 45, velocity: 300}
  - name: joint_a3  # axis 3: elbow
    type: revolute
    parent: link_2
    child: link_3
    origin: {xyz: [0.455, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -120, upper: 156, velocity: 360}
  - name: joint_a4  # axis 4: forearm roll
    type: revolute
    parent: link_3
    child: link_4
    origin: {xyz: [0.42, 0, 0.025]}
    axis: [-1, 0, 0]
    limits: {lower: -185, upper: 185, velocity: 450}
  - name: joint_a5  # axis 5: wrist bend
    type: revolute
    parent: link_4
    child: link_5
    axis: [0, 1, 0]
    limits: {lower: -120, upper: 120, velocity: 450}
  - name: joint_a6  # axis 6: flange roll
    type: revolute
    parent: link_5
    child: link_6
    axis: [-1, 0, 0]
    limits: {lower: -350, upper: 350, velocity: 540}
  - name: joint_a6-tool0  # the flange
    type: fixed
    parent: link_6
    child: tool0
    origin: {xyz: [0.09, 0, 0], rpy: [0, 90, 0]}
chain: {base: base_link, tip: tool0}

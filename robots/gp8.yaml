# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Yaskawa Motoman GP8: 6-axis industrial arm with a spherical wrist.
#
# OPW parameters (metres): a1 = 0.04, a2 = -0.04, b = 0, c1 = 0.33, c2 = 0.345, c3 = 0.34, c4 = 0.08;
# offsets = [0, 0, -90, 0, 0, 180] deg, sign_corrections = [1, 1, -1, -1, -1, -1].
# Source of the parameters: robot-parameters.md, section (a2) (derived from ros-industrial/motoman
# motoman_gp8_support gp8_macro.xacro; checked there).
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
name: gp8
units: {length: m, angle: deg}
links: [base_link, link_1_s, link_2_l, link_3_u, link_4_r, link_5_b, link_6_t, tool0]
joints:
  - name: joint_1_s  # axis 1: base rotation about the vertical
    type: revolute
    parent: base_link
    child: link_1_s
    axis: [0, 0, 1]
    limits: {lower: -170, upper: 170, velocity: 455}
  - name: joint_2_l  # axis 2: shoulder
    type: revolute
    parent: link_1_s
    child: link_2_l
    origin: {xyz: [0.04, 0, 0.33]}
    axis: [0, 1, 0]
    limits: {lower: -65, upper: 145, velocity: 387}
  - name: joint_3_u  # axis 3: elbow
    type: revolute
    parent: link_2_l
    child: link_3_u
    origin: {xyz: [0, 0, 0.345]}
    axis: [0, -1, 0]
    limits: {lower: -70, upper: 190, velocity: 520}
  - name: joint_4_r  # axis 4: forearm roll
    type: revolute
    parent: link_3_u
    child: link_4_r
    origin: {xyz: [0.34, 0, 0.04]}
    axis: [-1, 0, 0]
    limits: {lower: -190, upper: 190, velocity: 550}
  - name: joint_5_b  # axis 5: wrist bend
    type: revolute
    parent: link_4_r
    child: link_5_b
    axis: [0, -1, 0]
    limits: {lower: -135, upper: 135, velocity: 550}
  - name: joint_6_t  # axis 6: flange roll
    type: revolute
    parent: link_5_b
    child: link_6_t
    axis: [-1, 0, 0]
    limits: {lower: -360.6, upper: 360.6, velocity: 1002}
  - name: joint_6_t-tool0  # the flange
    type: fixed
    parent: link_6_t
    child: tool0
    origin: {xyz: [0.08, 0, 0], rpy: [180, -90, 0]}
chain: {base: base_link, tip: tool0}

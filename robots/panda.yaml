# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Franka Emika Panda (FER): 7-axis collaborative arm.
# Source: frankaemika/docs, source/control_parameters.rst, "Denavit-Hartenberg parameters"
# (modified / Craig convention: each row holds a_{i-1} and alpha_{i-1}; the last row is the fixed
# flange, d = 0.107 m), and source/control-parameters-joint-panda.csv for the limits (rad),
# speeds (rad/s) and torques (N m); as tabulated in robot-parameters.md section (a).
# Frames: panda_link0 is DH frame 0, panda_link8 the flange (the fixed row). The Franka Hand
# adds Rz(-pi/4) (panda_hand) and its TCP 0.1034 m further along z (panda_hand_tcp).
# (The FR3 has the same geometry with other limits; it is not this file.)
name: panda
dh:
  convention: modified
  base_link: panda_link0
  rows:
    - {joint: panda_joint1, link: panda_link1, d: 0.333, a: 0, alpha: 0, limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175, effort: 87}}
    - {joint: panda_joint2, link: panda_link2, d: 0, a: 0, alpha: -pi/2, limits: {lower: -1.7628, upper: 1.7628, velocity: 2.175, effort: 87}}
    - {joint: panda_joint3, link: panda_link3, d: 0.316, a: 0, alpha: pi/2, limits: {lower: -2.8973, upper: 2.8973, velocity: 2.175, effort: 87}}
    - {joint: panda_joint4, link: panda_link4, d: 0, a: 0.0825, alpha: pi/2, limits: {lower: -3.0718, upper: -0.0698, velocity: 2.175, effort: 87}}
    - {joint: panda_joint5, link: panda_link5, d: 0.384, a: -0.0825, alpha: -pi/2, limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61, effort: 12}}
    - {joint: panda_joint6, link: panda_link6, d: 0, a: 0, alpha: pi/2, limits: {lower: -0.0175, upper: 3.7525, velocity: 2.61, effort: 12}}
    - {joint: panda_joint7, link: panda_link7, d: 0, a: 0.088, alpha: pi/2, limits: {lower: -2.8973, upper: 2.8973, velocity: 2.61, effort: 12}}
    - {joint: panda_joint8, link: panda_link8, type: fixed, d: 0.107, a: 0, alpha: 0}  # the flange
frames:
  - {name: panda_hand, link: panda_link8, origin: {rpy: [0, 0, -pi/4]}}
  - {name: panda_hand_tcp, link: panda_link8, origin: {xyz: [0, 0, 0.1034], rpy: [0, 0, -pi/4]}}
chain: {base: panda_link0, tip: panda_link8}

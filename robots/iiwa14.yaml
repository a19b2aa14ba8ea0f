# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# KUKA LBR iiwa 14 R820: 7-axis collaborative arm (S-R-S: shoulder, elbow and wrist joints
# intersect).
# Source: standard DH derived in robot-parameters.md section (a) from
# IFL-CAMP/iiwa_stack iiwa_description/urdf/iiwa14.xacro (d1 = 0.1575 + 0.2025, d3 = 0.2045 +
# 0.2155, d5 = 0.1845 + 0.2155, d7 = 0.081 + 0.045 to iiwa_link_ee).
# KUKA publishes no DH table; the derived table equals the xacro to 1e-15 (per the reference).
# Limits (deg) and speeds (deg/s): ros-industrial/kuka_experimental
# kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf.
# Frames: iiwa_link_0 (the mounting flange on the floor) is DH frame 0; iiwa_link_ee (the media
# flange) is DH frame 7. All joint directions match the URDF. link1..link7 are the bodies moved
# by each joint, with kinc's standard-DH link frames (on the joint's own axis), not the URDF's.
name: iiwa14
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: iiwa_link_0
  flange: iiwa_link_ee
  rows:
    - {joint: iiwa_joint_1, d: 0.36, a: 0, alpha: -90, limits: {lower: -170, upper: 170, velocity: 85}}
    - {joint: iiwa_joint_2, d: 0, a: 0, alpha: 90, limits: {lower: -120, upper: 120, velocity: 85}}
    - {joint: iiwa_joint_3, d: 0.42, a: 0, alpha: 90, limits: {lower: -170, upper: 170, velocity: 100}}
    - {joint: iiwa_joint_4, d: 0, a: 0, alpha: -90, limits: {lower: -120, upper: 120, velocity: 75}}
    - {joint: iiwa_joint_5, d: 0.4, a: 0, alpha: -90, limits: {lower: -170, upper: 170, velocity: 130}}
    - {joint: iiwa_joint_6, d: 0, a: 0, alpha: 90, limits: {lower: -120, upper: 120, velocity: 135}}
    - {joint: iiwa_joint_7, d: 0.126, a: 0, alpha: 0, limits: {lower: -175, upper: 175, velocity: 135}}
chain: {base: iiwa_link_0, tip: iiwa_link_ee}

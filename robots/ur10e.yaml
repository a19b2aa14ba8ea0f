# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Universal Robots UR10e: 6-axis collaborative arm (standard DH, theta offsets all 0).
# Source: Universal Robots, "DH Parameters for calculations of kinematics and dynamics"
# (universal-robots.com support article), as tabulated in robot-parameters.md section (a); the
# same numbers are in ros-industrial/universal_robot ur_description/config/ur10e/default_kinematics.yaml.
# Limits: +-360 deg on every joint, the hardware range (ur_description's
# config/ur10e/joint_limits.yaml narrows the elbow to +-180 deg for planning); speeds (deg/s) and
# efforts (N m) from that joint_limits.yaml.
#
# Frames: DH frame 0 is UR's base frame (the controller's `base`, in ur_description the link
# `base_link_inertia`), which is ROS `base_link` turned by pi about z. Our root is `base_link`; the
# frame `base` marks DH frame 0, and DH frame 6 is `tool0` (= ROS wrist_3_link / tool0).
# link1..link6 are the bodies moved by each joint, with kinc's standard-DH link frames (on the
# joint's own axis), not the ROS link frames.
name: ur10e
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  base: {rpy: [0, 0, 180]}
  flange: tool0
  rows:
    - {joint: shoulder_pan_joint, d: 0.1807, a: 0, alpha: 90, limits: {lower: -360, upper: 360, velocity: 120, effort: 330}}  # base
    - {joint: shoulder_lift_joint, d: 0, a: -0.6127, alpha: 0, limits: {lower: -360, upper: 360, velocity: 120, effort: 330}}  # shoulder
    - {joint: elbow_joint, d: 0, a: -0.57155, alpha: 0, limits: {lower: -360, upper: 360, velocity: 180, effort: 150}}  # elbow
    - {joint: wrist_1_joint, d: 0.17415, a: 0, alpha: 90, limits: {lower: -360, upper: 360, velocity: 180, effort: 56}}  # wrist 1
    - {joint: wrist_2_joint, d: 0.11985, a: 0, alpha: -90, limits: {lower: -360, upper: 360, velocity: 180, effort: 56}}  # wrist 2
    - {joint: wrist_3_joint, d: 0.11655, a: 0, alpha: 0, limits: {lower: -360, upper: 360, velocity: 180, effort: 56}}  # wrist 3
frames:
  - {name: base, link: base_link, origin: {rpy: [0, 0, 180]}}  # DH frame 0 (UR's base frame)
chain: {base: base_link, tip: tool0}

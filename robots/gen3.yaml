# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Kinova Gen3 7-DOF: 7-axis arm with four unbounded joints (1, 3, 5, 7).
# Source: Kinova Gen3 User Guide, "classic DH" table (standard DH, base transform
# T_B0 = Rx(pi), lengths given as sums such as d1 = -(0.1564 + 0.1284)), as tabulated in
# robot-parameters.md section (a). Limits (deg, the guide's +-128.9, +-147.8, +-120.3; the
# kortex URDF uses +-2.24, +-2.57, +-2.09 rad), speeds (rad/s) and torques (N m): the guide and
# Kinovarobotics/ros_kortex GEN3-7DOF-NOVISION_FOR_URDF_ARM_V12.urdf.
# Frames: base_link is the robot base; DH frame 0 = base_link * Rx(pi) (z down); DH frame 7 is
# end_effector_link (the interface module). The guide rounds to 0.1 mm and omits a 0.175 mm
# wrist offset of the URDF: the two agree to about 0.7 mm (pitfall 7 of the reference).
name: gen3
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  base: {rpy: [180, 0, 0]}
  flange: end_effector_link
  rows:
    - {joint: joint_1, type: continuous, theta: 0, d: -0.2848, a: 0, alpha: 90, limits: {velocity: 80, effort: 39}}
    - {joint: joint_2, theta: 180, d: -0.0118, a: 0, alpha: 90, limits: {lower: -128.9, upper: 128.9, velocity: 80, effort: 39}}
    - {joint: joint_3, type: continuous, theta: 180, d: -0.4208, a: 0, alpha: 90, limits: {velocity: 80, effort: 39}}
    - {joint: joint_4, theta: 180, d: -0.0128, a: 0, alpha: 90, limits: {lower: -147.8, upper: 147.8, velocity: 80, effort: 39}}
    - {joint: joint_5, type: continuous, theta: 180, d: -0.3143, a: 0, alpha: 90, limits: {velocity: 70, effort: 9}}
    - {joint: joint_6, theta: 180, d: 0, a: 0, alpha: 90, limits: {lower: -120.3, upper: 120.3, velocity: 70, effort: 9}}
    - {joint: joint_7, type: continuous, theta: 180, d: -0.1674, a: 0, alpha: 180, limits: {velocity: 70, effort: 9}}
chain: {base: base_link, tip: end_effector_link}

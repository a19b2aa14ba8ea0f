# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# UFACTORY xArm 6: 6-axis arm with a spherical wrist offset (a5 = 76 mm).
# Source: UFACTORY, "Kinematic and dynamic parameters", xArm series, xArm 6 (docs.ufactory.cc
# support article), standard DH in mm with the maker's joint offsets, as tabulated in
# robot-parameters.md section (a): a2 = sqrt(284.5^2 + 53.5^2) = 289.48661454374707 mm and
# T2_offset = -atan(284.5 / 53.5) = -1.3849178728701894 rad, T3_offset = -T2_offset (the
# reference's prose prints a2 as 289.48866, a typo; its table has 0.2894866 m).
# Limits (rad): the defaults of xArm-Developer/xarm_ros xarm_description xarm6.urdf.xacro.
# Frames: link_base is DH frame 0; link_eef (the flange) is DH frame 6. link1..link6 are the
# bodies moved by each joint, with kinc's standard-DH link frames, not the xarm_ros link frames.
name: xarm6
units: {length: mm, angle: rad}
dh:
  convention: standard
  base_link: link_base
  flange: link_eef
  rows:
    - {joint: joint1, theta: 0, d: 267, a: 0, alpha: -pi/2, limits: {lower: -2*pi, upper: 2*pi}}
    - {joint: joint2, theta: -1.3849178728701894, d: 0, a: 289.48661454374707, alpha: 0, limits: {lower: -2.059, upper: 2.0944}}
    - {joint: joint3, theta: 1.3849178728701894, d: 0, a: 77.5, alpha: -pi/2, limits: {lower: -3.927, upper: 0.19198}}
    - {joint: joint4, theta: 0, d: 342.5, a: 0, alpha: pi/2, limits: {lower: -2*pi, upper: 2*pi}}
    - {joint: joint5, theta: 0, d: 0, a: 76, alpha: -pi/2, limits: {lower: -1.69297, upper: pi}}
    - {joint: joint6, theta: 0, d: 97, a: 0, alpha: 0, limits: {lower: -2*pi, upper: 2*pi}}
chain: {base: link_base, tip: link_eef}

# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# UFACTORY Lite 6: 6-axis arm.
# Source: modified DH (Craig: each row holds a_{i-1} and alpha_{i-1}) as fitted in
# robot-parameters.md section (a) to xArm-Developer/xarm_ros
# xarm_description/config/kinematics/default/lite6_default_kinematics.yaml, the maker's own
# kinematics file (it rounds pi/2 to 1.5708, so it agrees with this table to about 2.4e-5 m,
# pitfall 8 of the reference). The reference found no UFACTORY Lite 6 DH page to check against.
# Limits (deg): the lite6.urdf.xacro defaults.
# Frames: link_base is DH frame 0; link6 (the flange) is DH frame 6.
name: lite6
units: {length: m, angle: deg}
dh:
  convention: modified
  base_link: link_base
  rows:
    - {joint: joint1, link: link1, theta: 0, d: 0.2435, a: 0, alpha: 0, limits: {lower: -360, upper: 360}}
    - {joint: joint2, link: link2, theta: -90, d: 0, a: 0, alpha: -90, limits: {lower: -150, upper: 150}}
    - {joint: joint3, link: link3, theta: -90, d: 0, a: 0.2002, alpha: 180, limits: {lower: -3.5, upper: 300}}
    - {joint: joint4, link: link4, theta: 0, d: 0.22761, a: 0.087, alpha: 90, limits: {lower: -360, upper: 360}}
    - {joint: joint5, link: link5, theta: 0, d: 0, a: 0, alpha: 90, limits: {lower: -124, upper: 124}}
    - {joint: joint6, link: link6, theta: 0, d: 0.0625, a: 0, alpha: -90, limits: {lower: -360, upper: 360}}
chain: {base: link_base, tip: link6}

# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Unimation PUMA 560: 6-axis arm with a spherical wrist (the seed chapter's Figure 4.9; Pieper's
# decoupled position/orientation case, Section 4.4.2).
# Source: P. Corke, Robotics Toolbox for MATLAB, models/mdl_puma560.m (standard DH, theta
# offsets 0), as tabulated in robot-parameters.md section (a); kinematics from Corke and
# Armstrong-Helouvry, "A search for consensus among model parameters reported for the PUMA 560
# robot", ICRA 1994. Joint limits are mdl_puma560.m's qlim (deg).
# Frames: DH frame 0 is at shoulder height (d1 = 0; the Python toolbox adds a 0.67183 m pedestal,
# which is not included here). q = 0 is the toolbox's "L" pose qz; qr = [0, 90, -90, 0, 0, 0] deg
# is its vertical READY pose.
name: puma560
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  flange: flange
  rows:
    - {joint: joint1, d: 0, a: 0, alpha: 90, limits: {lower: -160, upper: 160}}  # waist
    - {joint: joint2, d: 0, a: 0.4318, alpha: 0, limits: {lower: -45, upper: 225}}  # shoulder
    - {joint: joint3, d: 0.15005, a: 0.0203, alpha: -90, limits: {lower: -225, upper: 45}}  # elbow
    - {joint: joint4, d: 0.4318, a: 0, alpha: 90, limits: {lower: -110, upper: 170}}  # wrist roll
    - {joint: joint5, d: 0, a: 0, alpha: -90, limits: {lower: -100, upper: 100}}  # wrist bend
    - {joint: joint6, d: 0, a: 0, alpha: 0, limits: {lower: -266, upper: 266}}  # flange roll
chain: {base: base_link, tip: flange}

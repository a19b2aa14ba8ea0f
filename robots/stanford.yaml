# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Stanford arm: 6-axis arm whose third joint is prismatic (an RRP positioning arm and a spherical
# wrist).
# Source: P. Corke, Robotics Toolbox for MATLAB, models/mdl_stanford.m (and the Python toolbox's
# models/DH/Stanford.py), standard DH, as tabulated in robot-parameters.md section (a); kinematics
# from Paul 1981 and Dobrotin and Scheinman 1973. The tool transform is the model's
# transl(0, 0, 0.263). The prismatic row has theta = -90 deg and d = q3, with the stroke
# 0.3048 .. 1.27 m (12 .. 50 in); the revolute limits are the model's (deg).
# (Corke's MDH variant mdl_stanford_mdh.m drops the a3 = 0.0203 m offset; this is the standard one.)
name: stanford
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  flange: flange
  rows:
    - {joint: joint1, d: 0.412, a: 0, alpha: -90, limits: {lower: -170, upper: 170}}
    - {joint: joint2, d: 0.154, a: 0, alpha: 90, limits: {lower: -170, upper: 170}}
    - {joint: joint3, type: prismatic, theta: -90, d: 0, a: 0.0203, alpha: 0, limits: {lower: 0.3048, upper: 1.27}}  # the boom
    - {joint: joint4, d: 0, a: 0, alpha: -90, limits: {lower: -170, upper: 170}}
    - {joint: joint5, d: 0, a: 0, alpha: 90, limits: {lower: -90, upper: 90}}
    - {joint: joint6, d: 0, a: 0, alpha: 0, limits: {lower: -170, upper: 170}}
  tool: {name: tool, origin: {xyz: [0, 0, 0.263]}}
chain: {base: base_link, tip: tool}

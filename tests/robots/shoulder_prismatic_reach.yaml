# yaml-language-server: $schema=../../schemas/kinc-robot.schema.json
#
# Test robot, not a shipped one: the smallest geometry of class
# `spherical-shoulder/prismatic-reach` (README, "IK"), made up for the tests (no real robot has
# it). Joints 1, 2, 3 meet at one point, joint 4 is prismatic, joints 5 and 6 intersect: a
# Stanford arm read from the flange. The tests crate compiles it like the shipped robots: it gets
# the same round-trip and completeness tests (tests/it/ik.rs, tests/it/ik_cases.rs) and its class
# is pinned in tests/it/classes.rs.
name: shoulder_prismatic_reach
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  flange: flange
  rows:
    - {joint: joint1, d: 0.3, a: 0, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint2, d: 0, a: 0, alpha: -90, limits: {lower: -180, upper: 180}}
    - {joint: joint3, d: 0.1, a: 0.05, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint4, type: prismatic, theta: 30, d: 0, a: 0.03, alpha: -90, limits: {lower: 0.3, upper: 0.9}}
    - {joint: joint5, d: 0.12, a: 0, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint6, d: 0.1, a: 0, alpha: 0, limits: {lower: -180, upper: 180}}
chain: {base: base_link, tip: flange}

# yaml-language-server: $schema=../../schemas/kinc-robot.schema.json
#
# Test robot, not a shipped one: the smallest geometry of class
# `spherical-wrist/intersecting-shoulder` (README, "IK"), made up for the tests (no real robot has
# it). Joints 1 and 2 intersect, joints 2 and 3 are skew (neither parallel nor intersecting), and
# joints 4, 5, 6 form a spherical wrist. The tests crate compiles it like the shipped robots: it
# gets the same round-trip and completeness tests (tests/it/ik.rs, tests/it/ik_cases.rs) and its
# class is pinned in tests/it/classes.rs.
name: wrist_intersecting_shoulder
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  flange: flange
  rows:
    - {joint: joint1, d: 0.35, a: 0, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint2, d: 0.08, a: 0.3, alpha: 60, limits: {lower: -180, upper: 180}}
    - {joint: joint3, d: 0.05, a: 0.1, alpha: -90, limits: {lower: -180, upper: 180}}
    - {joint: joint4, d: 0.35, a: 0, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint5, d: 0, a: 0, alpha: -90, limits: {lower: -180, upper: 180}}
    - {joint: joint6, d: 0.1, a: 0, alpha: 0, limits: {lower: -180, upper: 180}}
chain: {base: base_link, tip: flange}

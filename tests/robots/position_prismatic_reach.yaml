# yaml-language-server: $schema=../../schemas/kinc-robot.schema.json
#
# Test robot, not a shipped one: the smallest geometry of class `position/prismatic-reach`
# (README, "IK"), made up for the tests (no real robot has it). A spatial RRP arm placing its tip:
# joints 1 and 2 intersect, joint 3 is prismatic. The tests crate compiles it like the shipped
# robots: it gets the same round-trip and completeness tests (tests/it/ik.rs,
# tests/it/ik_cases.rs) and its class is pinned in tests/it/classes.rs.
name: position_prismatic_reach
units: {length: m, angle: deg}
dh:
  convention: standard
  base_link: base_link
  flange: flange
  rows:
    - {joint: joint1, d: 0.3, a: 0, alpha: -90, limits: {lower: -180, upper: 180}}
    - {joint: joint2, d: 0.1, a: 0, alpha: 90, limits: {lower: -180, upper: 180}}
    - {joint: joint3, type: prismatic, theta: -90, d: 0, a: 0.02, alpha: 0, limits: {lower: 0.2, upper: 0.8}}
chain: {base: base_link, tip: flange}

# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Flexiv Rizon 4: 7-axis collaborative arm that is not SRS (every pair of consecutive axes is
# offset by 20-35 mm somewhere), so no joint, given, leaves a closed-form 6R. Given joint 3,
# the other six are an offset-wrist 6R (axes 1-2 and 5-6 meet) that kinc solves by a complete
# one-dimensional search.
# Source: Flexiv's URDF of the Rizon 4, as collected in the test fixtures of
# personalrobotics/ssik (BSD-3-Clause; tests/data/urdf/offset-wrist/rizon4.urdf here): joint
# origins, axes and limits as there, with the URDF's rounded pi (3.141592654) written exactly.
name: rizon4
units: {length: m, angle: rad}
links: [base_link, link1, link2, link3, link4, link5, link6, link7, flange]
joints:
  - name: joint1
    type: revolute
    parent: base_link
    child: link1
    origin: {xyz: [0, 0, 0.155], rpy: [0, 0, -pi]}
    axis: [0, 0, 1]
    limits: {lower: -2.8798, upper: 2.8798, effort: 123, velocity: 2.0944}
  - name: joint2
    type: revolute
    parent: link1
    child: link2
    origin: {xyz: [0, 0.03, 0.21]}
    axis: [0, 1, 0]
    limits: {lower: -2.3562, upper: 2.3562, effort: 123, velocity: 2.0944}
  - name: joint3
    type: revolute
    parent: link2
    child: link3
    origin: {xyz: [0, 0.035, 0.205]}
    axis: [0, 0, 1]
    limits: {lower: -3.0543, upper: 3.0543, effort: 64, velocity: 2.4435}
  - name: joint4
    type: revolute
    parent: link3
    child: link4
    origin: {xyz: [-0.02, -0.03, 0.19], rpy: [0, 0, -pi]}
    axis: [0, 1, 0]
    limits: {lower: -1.9548, upper: 2.7751, effort: 64, velocity: 2.4435}
  - name: joint5
    type: revolute
    parent: link4
    child: link5
    origin: {xyz: [-0.02, 0.025, 0.195], rpy: [0, 0, -pi]}
    axis: [0, 0, 1]
    limits: {lower: -3.0543, upper: 3.0543, effort: 39, velocity: 4.8869}
  - name: joint6
    type: revolute
    parent: link5
    child: link6
    origin: {xyz: [0, 0.03, 0.19]}
    axis: [0, 1, 0]
    limits: {lower: -1.4835, upper: 4.6251, effort: 39, velocity: 4.8869}
  - name: joint7
    type: revolute
    parent: link6
    child: link7
    origin: {xyz: [-0.015, 0.073, 0.11], rpy: [0, -pi/2, 0]}
    axis: [0, 0, 1]
    limits: {lower: -3.0543, upper: 3.0543, effort: 39, velocity: 4.8869}
  - name: link7_to_flange
    type: fixed
    parent: link7
    child: flange
    origin: {xyz: [0, 0, 0.081], rpy: [0, 0, -pi]}
chain: {base: base_link, tip: flange}

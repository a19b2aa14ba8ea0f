# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Planar stereo head: two pinhole cameras 2d apart along the y axis of the cycloptic (stereo)
# frame, each on its own pan (verge) joint about z located at the pinhole.
# Source: the seed chapter "Kinematic Systems", Section 4.5.2, Figures 4.14 and 4.15 (left camera
# at y = +d: u_L = -f (y - d) / x; u_R = -f (y + d) / x) and Section 4.7.3 (Roger's focal length,
# 64 pixels). The camera model is Roger's (Section 4.2): 1-D images 128 pixels wide, f = 64 pixels,
# optical axis along camera +x, parallel to the stereo x axis at zero pan, pan range +-pi/2.
# The chapter leaves d symbolic; d = 0.08 m is Roger's BASELINE (half the distance between the
# eyes) from the Roger-the-Crab simulator's roger.h (see roger.yaml).
name: stereo_head
links: [head, left_eye, right_eye]
joints:
  - name: left_pan  # the left camera's verge angle, at (0, +d, 0)
    type: revolute
    parent: head
    child: left_eye
    origin: {xyz: [0, 0.08, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2}
  - name: right_pan  # the right camera's verge angle, at (0, -d, 0)
    type: revolute
    parent: head
    child: right_eye
    origin: {xyz: [0, -0.08, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2}
cameras:
  - {name: left_camera, link: left_eye, focal_length: 64, width: 128}
  - {name: right_camera, link: right_eye, focal_length: 64, width: 128}
chain: {base: head, tip: left_camera}

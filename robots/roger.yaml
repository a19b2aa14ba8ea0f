# yaml-language-server: $schema=../schemas/kinc-robot.schema.json
#
# Roger-the-Crab: the mobile, bi-manual planar robot of the seed chapter "Kinematic Systems",
# Section 4.2 (Figure 4.2): a mobile base with pose (x, y, theta0) in the world, two panning eyes
# (theta1, theta2; -pi/2 <= theta <= pi/2) and two planar 2R arms (theta3, theta4 and theta5,
# theta6) whose joints rotate continuously about the world z axis. The eye and shoulder frames
# V1, V2, A1, A2 are rigid translations of the base frame B along its y axis. Each eye is a 1-D
# pinhole camera (Section 4.5.1) with f = 64 pixels and a 128-pixel image (a +-45 deg field of
# view), looking along the base x axis at zero pan; the pan axis passes through the pinhole
# (Section 4.5.2).
#
# Source of the dimensions: the Roger-the-Crab simulator of R. Grupen (UMass Laboratory for
# Perceptual Robotics), file RogerSimulator/include/roger.h ("all the compile time constants that
# define Roger", 2009; read in the course copy wesnjazz/CS-403-Robotics): L_ARM1 = L_ARM2 = 0.5 m,
# ARM_OFFSET = 0.18 m (half the distance between the shoulders), BASELINE = 0.08 m (half the
# distance between the eyes), FOCAL_LENGTH = 64 pixels, NPIXELS = 128. The simulator's
# whole_body.c places the left eye and left arm at +y and the right ones at -y of the base.
# Chapter conventions: arm 1 (theta3, theta4, endpoint E1) is the left arm, arm 2 the right.
# The base is a `planar` joint (x, y and theta about z; kinc expands it into mobile_base_x,
# mobile_base_y and mobile_base_theta). The wheels' nonholonomic constraint is not kinematic
# structure and is not modelled.
name: roger
links: [world, base, left_eye, right_eye, left_upper_arm, left_forearm, right_upper_arm, right_forearm]
joints:
  - name: mobile_base  # (x, y, theta0) of frame B in the world
    type: planar
    parent: world
    child: base
    axis: [0, 0, 1]
  - name: left_eye_pan  # theta1, at V1 = B + (0, BASELINE, 0)
    type: revolute
    parent: base
    child: left_eye
    origin: {xyz: [0, 0.08, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2}
  - name: right_eye_pan  # theta2, at V2 = B + (0, -BASELINE, 0)
    type: revolute
    parent: base
    child: right_eye
    origin: {xyz: [0, -0.08, 0]}
    axis: [0, 0, 1]
    limits: {lower: -pi/2, upper: pi/2}
  - name: left_shoulder  # theta3, at A1 = B + (0, ARM_OFFSET, 0)
    type: continuous
    parent: base
    child: left_upper_arm
    origin: {xyz: [0, 0.18, 0]}
    axis: [0, 0, 1]
  - name: left_elbow  # theta4, L_ARM1 along the upper arm
    type: continuous
    parent: left_upper_arm
    child: left_forearm
    origin: {xyz: [0.5, 0, 0]}
    axis: [0, 0, 1]
  - name: right_shoulder  # theta5, at A2 = B + (0, -ARM_OFFSET, 0)
    type: continuous
    parent: base
    child: right_upper_arm
    origin: {xyz: [0, -0.18, 0]}
    axis: [0, 0, 1]
  - name: right_elbow  # theta6, L_ARM1 along the upper arm
    type: continuous
    parent: right_upper_arm
    child: right_forearm
    origin: {xyz: [0.5, 0, 0]}
    axis: [0, 0, 1]
frames:
  - {name: left_arm, link: base, origin: {xyz: [0, 0.18, 0]}}  # A1, the left shoulder frame
  - {name: right_arm, link: base, origin: {xyz: [0, -0.18, 0]}}  # A2, the right shoulder frame
  - {name: left_endpoint, link: left_forearm, origin: {xyz: [0.5, 0, 0]}}  # E1, L_ARM2 along the forearm
  - {name: right_endpoint, link: right_forearm, origin: {xyz: [0.5, 0, 0]}}  # E2
cameras:
  # Pinholes at the pan axes; optical axis = camera +x; u = -f y / x (Section 4.5.1).
  - {name: left_camera, link: left_eye, focal_length: 64, width: 128}
  - {name: right_camera, link: right_eye, focal_length: 64, width: 128}
chain: {base: base, tip: left_endpoint}

# A tree-form gripper attached to a link the table does not have.
name: arm
dh:
  convention: standard
  rows:
    - {theta: 0, d: 0.1, a: 0, alpha: 0, limits: {lower: -1, upper: 1}}
links: [finger]
joints:
  - name: finger_joint
    type: prismatic
    parent: flang
    child: finger
    limits: {lower: 0, upper: 0.04}

# A joint that follows a fixed joint.
name: r
links: [base, mount, upper]
joints:
  - {name: mount_joint, type: fixed, parent: base, child: mount}
  - name: shoulder
    type: continuous
    parent: mount
    child: upper
    mimic: {joint: mount_joint}

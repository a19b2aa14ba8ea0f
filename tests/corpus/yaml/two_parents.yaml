# `tip` has two parent joints.
name: r
links: [base, left, tip]
joints:
  - {name: to_left, type: fixed, parent: base, child: left}
  - {name: left_tip, type: continuous, parent: left, child: tip}
  - {name: base_tip, type: continuous, parent: base, child: tip}

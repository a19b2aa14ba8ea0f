# `inertia` is not a key of a joint, nor close to one.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
    parent: base
    child: upper
    inertia: 1.0

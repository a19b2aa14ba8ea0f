# The leader `fingr` is a typo of `finger`.
name: r
links: [palm, left, right]
joints:
  - {name: finger, type: continuous, parent: palm, child: left}
  - name: mirror
    type: continuous
    parent: palm
    child: right
    mimic: {joint: fingr, multiplier: -1}

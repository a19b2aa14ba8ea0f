# A fixed joint with a mimic.
name: r
links: [base, upper, tool]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
  - name: tool_joint
    type: fixed
    parent: upper
    child: tool
    mimic: {joint: shoulder}

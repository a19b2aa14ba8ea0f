# A frame on a link that does not exist.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
frames:
  - name: tool
    link: flange

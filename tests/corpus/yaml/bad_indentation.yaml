# A key indented deeper than its siblings.
name: r
links: [base, upper]
joints:
  - name: shoulder
    type: continuous
      parent: base
    child: upper

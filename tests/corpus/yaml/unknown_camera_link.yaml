# A camera on a link that does not exist.
name: r
links: [base, upper]
joints:
  - {name: shoulder, type: continuous, parent: base, child: upper}
cameras:
  - name: eye
    link: head
    focal_length: 500
    width: 640
    height: 480

# A camera with a zero focal length.
name: r
links: [base]
cameras:
  - name: eye
    link: base
    focal_length: 0
    width: 640
    height: 480

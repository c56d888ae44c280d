%YAML:1.0
---
info: "a made-up 640x480 webcam with mild barrel distortion, for the synthetic test recording"
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 560., 0., 321.3, 0., 558.4, 238.1, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.12, 0.08, 0.0004, -0.0003, 0. ]

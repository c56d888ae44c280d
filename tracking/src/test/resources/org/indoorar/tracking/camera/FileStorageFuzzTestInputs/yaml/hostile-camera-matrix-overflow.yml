%YAML:1.0
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1e400, 0., 319.5, 0., 1e-400, 239.5, 0., 0., 1. ]

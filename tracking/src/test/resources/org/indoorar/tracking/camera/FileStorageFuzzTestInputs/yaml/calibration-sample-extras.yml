%YAML:1.0
---
nr_of_frames: 2
image_width: 1280
image_height: 720
# flags:  +fix_principal_point
flags: 4
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.1e+02, 0., 6.4e+02, 0., 9.1e+02, 3.6e+02, 0., 0.,
       1. ]
distortion_coefficients: !!opencv-matrix
   rows: 8
   cols: 1
   dt: d
   data: [ 1.0e-01, -2.0e-01, 0., 0., 5.0e-02, .1, 0., 0. ]
per_view_reprojection_errors: !!opencv-matrix
   rows: 2
   cols: 1
   dt: f
   data: [ 3.1e-01, 3.3e-01 ]
image_points: !!opencv-nd-matrix
   sizes: [ 2, 54, 1 ]
   dt: "2f"
   data: [ 1., 2., 3., 4. ]
grid_points:
   - 0.
   - 1.

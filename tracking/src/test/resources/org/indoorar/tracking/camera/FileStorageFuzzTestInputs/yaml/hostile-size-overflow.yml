%YAML:1.0
extra: !!opencv-matrix
   rows: 65536
   cols: 65537
   dt: d
   data: [ 0., 0. ]
big: !!opencv-matrix
   rows: 2147483647
   cols: 2147483647
   dt: d
   data: [ 1. ]

<?xml version="1.0"?>
<opencv_storage>
<avg_reprojection_error>0.25</avg_reprojection_error>
<image_width>640</image_width>
<image_height>480</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    554.2562584220408 0. 319.5 0.
    554.2562584220408 239.5 0. 0.
    1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>1</rows>
  <cols>0</cols>
  <dt>d</dt>
  <data>
   </data></distortion_coefficients>
<flags><a>1</a><b><c>2</c></b></flags>
</opencv_storage>

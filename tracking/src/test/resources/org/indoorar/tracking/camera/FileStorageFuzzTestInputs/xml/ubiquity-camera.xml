<?xml version="1.0"?>
<opencv_storage>
<calibration_time>"ros camera_info"</calibration_time>
<image_width>1280</image_width>
<image_height>960</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    1006.126285753055 0. 655.8639244150409 0. 1004.015433012594
    490.6140221242933 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>5</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    0.1349735087283542 -0.2335869827451621 6.697030315075139e-04 4.846737465872353e-03 0.</data></distortion_coefficients>
</opencv_storage>

<?xml version="1.0"?>
<opencv_storage>
<extra type_id="opencv-matrix"><rows>65536</rows><cols>65537</cols><dt>d</dt><data>0 0</data></extra>
</opencv_storage>

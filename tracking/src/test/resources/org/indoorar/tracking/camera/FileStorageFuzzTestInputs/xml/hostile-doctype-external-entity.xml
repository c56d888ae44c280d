<?xml version="1.0"?>
<!DOCTYPE opencv_storage [
<!ENTITY x SYSTEM "file:///etc/passwd">
]>
<opencv_storage>
<image_width>&x;</image_width>
</opencv_storage>

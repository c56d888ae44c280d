%YAML:1.0
# café
image_width: 640

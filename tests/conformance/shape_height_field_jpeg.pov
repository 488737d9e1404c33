#version 3.7;
// shape_height_field_jpeg: a height field from a JPEG (libjpeg's decoding of
// data/img_smooth.jpg, made by tools/make-height-images.py): an 8-bit colour image, so red
// is the high byte of each height and green the low one.
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.6, -1.2> look_at <0.5, 0.2, 0.5> }
light_source { <-2, 5, -3> color rgb 1 }
height_field { jpeg "data/img_smooth.jpg" pigment { gradient y color_map { [0 rgb <0.2, 0.4, 0.1>] [1 rgb <1, 0.9, 0.8>] } } scale <1, 0.5, 1> }

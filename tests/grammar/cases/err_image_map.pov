#version 3.7;
// image_map, image_pattern and bump_map: a missing image names the folders tried; an IFF image is a
// named missing feature; POV-Ray 3.7's own errors (a map_type or interpolation it lacks,
// use_alpha outside image_pattern, image_map in a normal, a palette entry on an image without
// a palette, a file that is not of its type).
sphere { 0, 1 pigment { image_map { png "no_such_image.png" } } }
sphere { 0, 1 pigment { image_map { iff "no_such_image.iff" } } }
sphere { 0, 1 pigment { image_map { png "no_such_image.png" map_type 3 } } }
sphere { 0, 1 pigment { image_map { png "no_such_image.png" interpolate 1 } } }
sphere { 0, 1 pigment { image_map { png "no_such_image.png" use_alpha } } }
sphere { 0, 1 normal { image_map { png "no_such_image.png" } } }
sphere { 0, 1 normal { bump_map { png "err_image_map.pov" bump_size 2 } } }
sphere { 0, 1 pigment { image_pattern { ppm "err_image_map.pov" } } }

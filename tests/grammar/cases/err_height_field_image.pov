#version 3.7;
// A missing image names the folders tried; a file that is not the image type named; a type
// povc cannot tell.
height_field { png "no_such_heights.png" }
height_field { png "err_height_field_image.pov" }
height_field { "heights" }

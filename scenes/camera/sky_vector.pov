// sky_vector.pov -- tilting the camera with the sky vector
//
// `look_at` alone does not fix a camera: it could still roll around its
// viewing direction.  The `sky` vector says which way is "up" for the
// camera; it defaults to y.  Tilting it sideways rolls the picture, the way
// you tilt your head.  Here `sky <0.5, 1, 0>` rolls the view by about 27
// degrees, so the horizon and the upright posts are slanted.  The objects
// themselves have not moved.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> sky <0.5, 1, 0> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
cylinder { <-2, 0, 0>, <-2, 2.5, 0>, 0.2 pigment { color rgb <0.9, 0.3, 0.2> } }
cylinder { <2, 0, 0>, <2, 2.5, 0>, 0.2 pigment { color rgb <0.2, 0.4, 0.9> } }
sphere { <0, 1, 0>, 0.8 pigment { color rgb <0.3, 0.8, 0.3> } }

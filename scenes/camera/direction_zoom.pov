// direction_zoom.pov -- zooming with the direction vector
//
// Without `angle`, the field of view of a perspective camera comes from the
// lengths of `direction` and `right`: the image plane sits |direction| units
// in front of the camera and is |right| units wide.  A longer direction
// vector moves the image plane away, so the same width covers a narrower
// cone -- a telephoto lens.  `direction z*3` here is three times the default
// length, so the scene is magnified three times compared with the default
// camera, and the perspective looks flatter.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -14> direction z*3 right x*image_width/image_height look_at <0, 0.8, 0> }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <0.3, 0, -0.7>, <1.7, 1.4, 0.7> rotate y*25 pigment { color rgb <0.3, 0.6, 0.9> } }

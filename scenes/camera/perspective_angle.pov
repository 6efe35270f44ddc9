// perspective_angle.pov -- the standard pinhole camera and its field of view
//
// The default camera is `perspective`: every ray starts at `location` and
// passes through a point on a flat image plane in front of it, like light
// entering a pinhole camera.  `angle` sets the horizontal field of view in
// degrees; a larger angle sees more of the scene but makes everything
// smaller and stretches shapes near the image edges.  `right
// x*image_width/image_height` makes the picture as wide as the image, so
// spheres stay round.  Here angle 75 (the default is about 67) shows the
// red sphere in the middle and a box and a cylinder towards the sides.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { perspective location <0, 1.5, -5> look_at <0, 1, 0> right x*image_width/image_height angle 75 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

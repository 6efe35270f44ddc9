// panoramic.pov -- the cylindrical panorama
//
// The `panoramic` camera sweeps rays around a vertical axis: the horizontal
// image position becomes an angle, as if the film were wrapped around a
// cylinder with the camera at its axis.  Vertical lines stay straight and
// vertical, but horizontal lines curve, and the floor below the camera is
// strongly stretched near the bottom edge.  Compare the upright cylinder and
// box with how they look in fisheye.pov.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { panoramic location <0, 1.5, -4> look_at <0, 1, 0> angle 180 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

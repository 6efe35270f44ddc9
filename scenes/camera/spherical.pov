// spherical.pov -- the equirectangular world map
//
// A `spherical` camera turns the image into longitude (left to right) and
// latitude (top to bottom) around the camera, like a world map.  With
// `angle 360` it sees all the way round horizontally (and 180 degrees
// vertically, the default): the scene in front is in the middle and the
// sides show the floor and sky behind the camera.  The floor fills the
// lower half and the sky the upper half.  Such images are used as
// environment maps and for 360-degree viewers.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { spherical location <0, 1.5, -4> look_at <0, 1, 0> angle 360 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

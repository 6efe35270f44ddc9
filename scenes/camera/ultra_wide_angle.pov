// ultra_wide_angle.pov -- a very wide lens without black corners
//
// `ultra_wide_angle` is similar to the fisheye but maps the horizontal and
// vertical angles separately, so the whole rectangle is filled: angle 180
// spans half the world across the image width.  Straight lines bend in its
// own way -- the horizon sags towards the image edges -- and the corners are
// stretched.  It is a useful lens for seeing a whole room at once.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { ultra_wide_angle location <0, 1.5, -4> look_at <0, 1, 0> angle 180 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

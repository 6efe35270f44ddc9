// fisheye.pov -- the fisheye lens
//
// A `fisheye` camera maps the angle between a ray and the viewing direction
// linearly onto the distance from the image centre, so `angle 180` packs a
// whole half of the world into a circle.  Straight lines bend into curves,
// more strongly the farther they are from the centre, and the corners of the
// image, outside the circle, get no rays at all and stay black.  Look at the
// horizon bending into an arc and the checker floor bulging towards you.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { fisheye location <0, 1.5, -4> look_at <0, 1, 0> angle 180 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

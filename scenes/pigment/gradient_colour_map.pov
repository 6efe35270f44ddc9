// gradient_colour_map.pov -- colour maps turn a number into a colour
//
// Most patterns produce a number between 0 and 1 at every point, and a
// `color_map` turns that number into a colour by blending between listed
// entries.  `gradient x` is the simplest such pattern: the value is just the
// fractional part of x, repeating every unit.  Scaled by 6 it runs once across
// this 6-unit-wide panel, which shows the colour map from left to right:
// red, yellow, blue and back to red.  Between entries the colours blend
// linearly.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-3, 0, 0>, <3, 2, 0.2> pigment { gradient x color_map { [0 color rgb <1, 0, 0>] [0.33 color rgb <1, 1, 0>] [0.66 color rgb <0, 0.6, 1>] [1 color rgb <1, 0, 0>] } scale 6 translate -3*x } }

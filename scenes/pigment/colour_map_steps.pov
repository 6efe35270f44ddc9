// colour_map_steps.pov -- hard steps in a colour map
//
// Two colour-map entries at the same value make a sharp edge instead of a
// blend: the colour jumps at that point.  The upper panel blends smoothly
// from yellow to red to blue.  The lower panel uses the same colours, but
// each one is repeated at the position where the next begins, which gives
// three flat bands with hard edges -- the trick used for stripes, flags and
// cartoon shading.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 1.2, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { color rgb 0.8 } }
box { <-3, 1.4, 0>, <3, 2.4, 0.2>
  pigment { gradient x color_map { [0 color rgb <1, 0.9, 0>] [0.5 color rgb <0.9, 0.1, 0.1>] [1 color rgb <0.1, 0.2, 0.9>] } scale 6 translate -3*x } }
box { <-3, 0.2, 0>, <3, 1.2, 0.2>
  pigment { gradient x color_map { [0 color rgb <1, 0.9, 0>] [0.333 color rgb <1, 0.9, 0>] [0.333 color rgb <0.9, 0.1, 0.1>]
                                   [0.667 color rgb <0.9, 0.1, 0.1>] [0.667 color rgb <0.1, 0.2, 0.9>] [1 color rgb <0.1, 0.2, 0.9>] } scale 6 translate -3*x } }

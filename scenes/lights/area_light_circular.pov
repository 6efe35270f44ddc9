// area_light_circular.pov -- round, adaptive area lights
//
// A square grid of lamps gives shadows with slightly squarish blurred edges.
// `circular` bends the grid into a disc, and `orient` turns that disc to
// face every point being lit, as a spherical lamp would.  `adaptive 1`
// saves time: it first tests only the grid corners and subdivides only where
// they disagree, i.e. near shadow edges.  The green box is partly
// transparent (filter), so the light that does pass through it is tinted
// green and its shadow is coloured.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -9> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <3, 6, -2> color rgb 1 area_light x*1.5, y*1.5, 5, 5 adaptive 1 circular orient }

plane { y, 0 pigment { color rgb 1 } }
sphere { <-1.5, 1, 0>, 0.8 pigment { color rgb <1, 0.3, 0.3> } }
box { <0.3, 0, -0.5>, <1.3, 2, 0.5> pigment { color rgbf <0.2, 1, 0.2, 0.7> } }

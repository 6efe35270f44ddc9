// assumed_gamma.pov -- the gamma of the colour numbers
//
// Screens do not show brightness in proportion to the pixel value, so images
// are stored "gamma encoded".  `assumed_gamma` tells POV-Ray in which space
// the colours in the scene file are meant.  With `assumed_gamma 1.0` (used
// by every other scene here) colours are linear light, which makes lighting
// physically right.  This scene uses `assumed_gamma 2.2`, the old habit of
// writing colours as they would appear on screen: the same numbers now give
// darker mid-tones and a harsher fall-off from light to shadow.

#version 3.7;
global_settings { assumed_gamma 2.2 }

camera { location <0, 2, -6> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <5, 8, -5> color rgb 1 }
light_source { <-6, 4, -3> color rgb <0.3, 0.3, 0.4> }

plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.2, 0.3, 0.5> } }
sphere { <-1.5, 1, 0>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
sphere { <1.2, 0.7, -0.5>, 0.7 pigment { color rgb <0.2, 0.8, 0.3> } finish { specular 0.6 roughness 0.02 } }

// spotted_patterns.pov -- patterns defined by distance and angle
//
// Three patterns computed from simple geometry.  `spherical` (left) is 1 at
// the origin and falls to 0 at distance 1: a round glow.  `onion` (middle) is
// the fractional part of the distance from the origin: concentric rings,
// here scaled to 0.3 units apart.  `radial` (right) is the angle around the
// y axis divided by 360 degrees; `frequency 6` repeats it six times and
// `rotate x*90` stands it up to face the camera, making a fan of wedges.
// Each panel is moved so the pattern's centre sits in its middle.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-3.3, 0.2, 0>, <-1.3, 2.2, 0.1> pigment { spherical color_map { [0 color rgb 0.1] [1 color rgb <1, 0.8, 0.2>] } scale 1 translate <-2.3, 1.2, 0> } }
box { <-1, 0.2, 0>, <1, 2.2, 0.1> pigment { onion color_map { [0 color rgb 0.1] [1 color rgb <0.3, 0.8, 1>] } scale 0.3 translate <0, 1.2, 0> } }
box { <1.3, 0.2, 0>, <3.3, 2.2, 0.1> pigment { radial frequency 6 color_map { [0 color rgb 0.1] [1 color rgb <1, 0.3, 0.5>] } rotate x*90 translate <2.3, 1.2, 0> } }

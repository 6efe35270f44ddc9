// planar_boxed.pov -- boxed and cylindrical patterns
//
// `boxed` is 1 in the centre and falls off linearly to 0 at the surface of the
// cube from -1 to 1, so it draws nested squares of colour (left).
// `cylindrical` does the same with the distance from the y axis: 1 on the
// axis, 0 at distance 1.  Turned with `rotate x*90` the axis points at the
// camera and the pattern becomes a round glow (right).  These patterns are
// often used as masks, for example to fade a texture out towards an edge.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-3, 0.2, 0>, <-0.5, 2.4, 0.1> pigment { boxed color_map { [0 color rgb 0.1] [1 color rgb <0.9, 0.6, 0.1>] } scale 1.1 translate <-1.75, 1.3, 0> } }
box { <0.5, 0.2, 0>, <3, 2.4, 0.1> pigment { cylindrical color_map { [0 color rgb 0.1] [1 color rgb <0.3, 0.9, 0.4>] } scale 1.1 rotate x*90 translate <1.75, 1.3, 0> } }

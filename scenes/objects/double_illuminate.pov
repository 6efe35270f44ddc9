// double_illuminate.pov -- lighting both sides of a surface
//
// Normally a surface is lit only on the side that faces the light; seen from
// the other side it is dark.  `double_illuminate` lights it from both sides,
// as if it were thin.  Two half-spheres (spheres clipped open) face the
// camera with their inside, with the light behind them.  The left bowl is
// dark inside.  The right one has double_illuminate: its inside takes the
// light falling on its outside, so it shines where the light hits the back.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <0, 6, 6> color rgb 1 }
light_source { <0, 4, -8> color rgb 0.15 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-1.4, 1.1, 0>, 1 clipped_by { plane { -z, 0 } } translate z*0.001
  pigment { color rgb <0.9, 0.8, 0.4> } }
sphere { <1.4, 1.1, 0>, 1 clipped_by { plane { -z, 0 } } translate z*0.001
  pigment { color rgb <0.9, 0.8, 0.4> } double_illuminate }

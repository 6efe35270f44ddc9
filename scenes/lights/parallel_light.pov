// parallel_light.pov -- light from very far away
//
// The sun is so far away that its rays arrive practically parallel.  A
// `parallel` light imitates that: every shadow ray goes in the same direction,
// from the light position towards `point_at`, wherever the lit point is.  So
// shadows of equal objects are all the same size and point the same way.
// The row of equal poles here casts a row of equal, parallel shadows.  With
// an ordinary point light close by (try removing `parallel`) the shadows
// would fan out from below the light and grow longer far from it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 6, -9> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-2, 4, -1> color rgb 1 parallel point_at <0, 0, 0> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
#declare I = -3;
#while (I <= 3)
  cylinder { <I * 1.2, 0, 0>, <I * 1.2, 1.5, 0>, 0.12 pigment { color rgb <0.8, 0.3, 0.2> } }
  #declare I = I + 1;
#end

// iridescence.pov -- thin-film interference (irid)
//
// A soap bubble or an oil film shows rainbow colours because light reflected
// from the top and bottom of a very thin layer interferes.  `irid { amount
// thickness t turbulence tb }` approximates this by shifting the colour of
// the diffuse light depending on the angle at which the light hits the
// surface and on the film thickness.  All three spheres are white; the irid
// amount grows from left to right (0.3, 0.6, 0.9).  Look how the tint shifts
// from the lit centre of each sphere towards its edge.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.9, 0.9> } finish { irid { 0.3 thickness 0.4 } phong 0.5 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.9, 0.9> } finish { irid { 0.6 thickness 0.4 } phong 0.5 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.9, 0.9> } finish { irid { 0.9 thickness 0.4 } phong 0.5 } }

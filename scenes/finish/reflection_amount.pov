// reflection_amount.pov -- mirror reflection, from none to full
//
// `reflection` makes a surface send a second ray in the mirror direction and
// adds a share of what that ray sees.  The surface's own diffuse colour is
// still added on top, so a strongly reflecting object usually gets a low
// diffuse value to avoid looking too bright.  Left: reflection 0.1, a hint of
// the floor.  Middle: 0.4.  Right: a near-perfect mirror, 0.9 with diffuse
// 0.1; it shows the checker floor, the other spheres and the sky colour.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.8, 0.8, 0.85> } finish { reflection 0.1 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.8, 0.8, 0.85> } finish { reflection 0.4 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.8, 0.8, 0.85> } finish { reflection 0.9 diffuse 0.1 ambient 0 } }

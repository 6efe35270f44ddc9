// ior_cylinder.pov -- a glass of water as a lens
//
// A round glass rod bends light only in one direction: across its axis.
// Looking through this upright water cylinder (ior 1.33) the checker floor
// and wall behind it are flipped left-to-right and magnified sideways, but
// not vertically -- the vertical edges of the squares stay straight.  This is
// what you see through a glass of water.  Near the left and right edges the
// rays graze the surface and reflect instead, showing a thin dark rim.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 1, -3> look_at <0, 0, 0> right x*image_width/image_height }
background { color rgb <0.4, 0.6, 0.9> }
light_source { <3, 6, -6> color rgb 1 }

plane { y, -1 pigment { checker color rgb 1 color rgb 0.2 scale 0.25 } }
plane { -z, -2 pigment { checker color rgb <1, 0.9, 0.7> color rgb <0.3, 0.2, 0.1> scale 0.25 } }
cylinder { <0, -0.95, 0>, <0, 0.6, 0>, 0.5 pigment { color rgbt <1, 1, 1, 0.9> } interior { ior 1.33 } }

// brilliance.pov -- brilliance: how fast diffuse light falls off
//
// Normally diffuse light follows the cosine of the angle of incidence.
// `brilliance` raises that cosine to a power: above 1 the light concentrates
// on the part of the surface facing the light and the shading falls off
// quickly towards the edges, a look typical of metals; below 1 the light
// spreads further round the object.  Left to right: brilliance 0.3, 1 (the
// default) and 5.  Look where the bright area ends on each sphere.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.8, 0.3> } finish { brilliance 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.8, 0.3> } finish { brilliance 1 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.8, 0.3> } finish { brilliance 5 } }

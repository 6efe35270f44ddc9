// reflection_fresnel.pov -- reflection that depends on the viewing angle
//
// Most real surfaces reflect more when seen at a grazing angle: a lake is a
// mirror near the horizon but transparent at your feet.  `reflection { min,
// max }` blends between two values by angle, and `fresnel` uses the physical
// Fresnel formula with the interior's ior instead.  `falloff` and `exponent`
// shape the blend.  Left: constant reflection 0.5.  Middle: from 0 facing the
// camera to 1 at the rim (falloff 2).  Right: Fresnel reflection with ior
// 1.5, like varnish -- weak in the centre, strong around the edge.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.2, 0.4, 0.9> } finish { reflection 0.5 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.2, 0.4, 0.9> } finish { reflection { 0, 1 falloff 2 } } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.2, 0.4, 0.9> } finish { reflection { 0, 1 fresnel } } interior { ior 1.5 } }

// specular_roughness.pov -- Blinn specular highlights
//
// `specular` is a second highlight model.  Instead of the mirrored light
// direction it uses the "half-way" vector between the light and the eye and
// compares it with the surface normal; `roughness` sets the spot size (small
// values give small, sharp spots).  The result looks like phong but behaves
// more naturally at grazing angles.  From left to right the roughness is
// 0.1, 0.02 and 0.002: the same brightness, ever smaller spots.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.2, 0.5, 0.9> } finish { specular 0.8 roughness 0.1 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.2, 0.5, 0.9> } finish { specular 0.8 roughness 0.02 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.2, 0.5, 0.9> } finish { specular 0.8 roughness 0.002 } }

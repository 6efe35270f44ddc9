// filter_transmit.pov -- two kinds of transparency: filter and transmit
//
// A colour can carry two transparency values.  `transmit` (rgbt) lets light
// through unchanged, like a net curtain: the background looks the same, only
// mixed with the object's colour.  `filter` (rgbf) lets light through tinted
// by the object's colour, like stained glass: a red filter passes only red.
// Both spheres are red and 70 % transparent.  Left: transmit -- the checker
// behind looks greyish-pink.  Right: filter -- the white squares turn red and
// the shadow on the floor is red too, because shadow rays are filtered as
// well.  No ior is given, so the rays pass straight through.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 1 color rgb 0.2 } }
plane { -z, -3 pigment { checker color rgb 1 color rgb 0.2 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgbt <1, 0.2, 0.2, 0.7> } }
sphere { <1.3, 1, 0>, 1 pigment { color rgbf <1, 0.2, 0.2, 0.7> } }

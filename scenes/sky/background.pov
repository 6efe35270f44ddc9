// background.pov -- what rays see when they hit nothing
//
// A ray that misses every object returns the `background` colour (black if
// none is given).  It is not a surface: it is not lit, casts no shadow and
// has no position, but reflections of the background appear in mirrors.
// Here a blue background fills the sky, and the mirror sphere reflects both
// the floor and the blue above it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.9> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <0, 1, 0>, 1 pigment { color rgb 0.8 } finish { reflection 0.7 diffuse 0.2 } }

// shadowless.pov -- lights that cast no shadows
//
// A `shadowless` light brightens every surface facing it but never sends
// shadow rays, so nothing can block it.  Artists use it as a fill light: it
// lifts the dark sides without adding a second, confusing set of shadows.
// Here a normal light on the left casts the only shadows, while a shadowless
// bluish light from the right softens the dark sides of the objects.  Look
// at the floor: there is exactly one shadow per object, yet the right sides
// of the objects are lit blue.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-5, 7, -4> color rgb 0.9 }
light_source { <5, 2, -3> color rgb <0.3, 0.35, 0.6> shadowless }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.9, 0.8, 0.6> } }
box { <0.6, 0, -0.6>, <2, 1.6, 0.8> rotate y*-20 pigment { color rgb <0.9, 0.8, 0.6> } }

// no_shadow.pov -- objects that cast no shadow
//
// `no_shadow` tells the ray tracer to ignore an object when it tests shadow
// rays: the object is still drawn and lit, but light passes through it as if
// it were not there.  This is handy for light bulbs placed around a light
// source, or for objects that should look like they float in light.  Of the
// two equal spheres here, only the left one casts a shadow; the floor under
// the right one is fully lit.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-2, 8, -4> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-1.5, 1.2, 0>, 0.9 pigment { color rgb <0.9, 0.4, 0.2> } }
sphere { <1.5, 1.2, 0>, 0.9 pigment { color rgb <0.9, 0.4, 0.2> } no_shadow }

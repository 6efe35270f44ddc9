// reflection_exponent.pov -- reshaping the brightness of reflections
//
// `reflection { amount exponent e }` does not add the reflected colour as it
// is: the colour is raised to the power 1/e first.  Reflected colours are
// between 0 and 1, so an exponent below 1 darkens them, the dim parts most,
// and an exponent above 1 brightens them.  Both spheres reflect 50 % of the
// scene.  Left: the default exponent 1.  Right: exponent 0.4 -- the same
// reflection, but darker and with more contrast: the sky turns deep blue and
// the grey checker squares almost black.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.1 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgb 0.2 } finish { reflection { 0.5 } } }
sphere { <1.3, 1, 0>, 1 pigment { color rgb 0.2 } finish { reflection { 0.5 exponent 0.4 } } }

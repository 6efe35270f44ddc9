// conserve_energy.pov -- reflection that takes light away from transparency
//
// A clear glass surface reflects some light and lets the rest through.
// By default POV-Ray simply adds the reflection on top of the transmitted
// light, so a transparent, reflective object can end up brighter than the
// light that reached it.  `conserve_energy` makes the transmitted part
// smaller by what is reflected.  Both balls are the same clear glass with
// strong reflection 0.5.  The left one adds both in full and comes out
// almost white; the right one uses conserve_energy, so the floor seen
// through it is dimmer by what went into the reflection and it looks like
// real glass.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }

plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <-1.3, 1, 0>, 1 pigment { color rgbf <1, 1, 1, 1> } finish { reflection 0.5 diffuse 0 ambient 0 } interior { ior 1.5 } }
sphere { <1.3, 1, 0>, 1 pigment { color rgbf <1, 1, 1, 1> } finish { reflection 0.5 diffuse 0 ambient 0 conserve_energy } interior { ior 1.5 } }

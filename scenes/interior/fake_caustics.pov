// fake_caustics.pov -- faking the bright spot under a glass ball
//
// A real glass ball focuses light into a bright spot on the floor (a
// caustic).  A Whitted ray tracer cannot find it: shadow rays travel in
// straight lines and are only dimmed by transparent objects.  The interior
// keyword `caustics` fakes the effect by making the shadow of a transparent
// object brighter where the shadow ray passes through it nearly straight
// -- near the middle of the ball's shadow.  Left: no caustics, an evenly
// tinted shadow.  Right: `caustics 1`, a bright core in the shadow.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 5, -5> look_at <0, 0.3, 0> right x*image_width/image_height }
light_source { <0, 6, 5> color rgb 1 }

plane { y, 0 pigment { color rgb 0.9 } }
sphere { <-1.4, 1, 0>, 0.9 pigment { color rgbf <1, 1, 1, 0.6> } interior { ior 1.5 } }
sphere { <1.4, 1, 0>, 0.9 pigment { color rgbf <1, 1, 1, 0.6> } interior { ior 1.5 caustics 1 } }

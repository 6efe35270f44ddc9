// function_noise_generator.pov -- a function pattern follows the scene's noise generator
//
// global_settings { noise_generator 1 } picks POV-Ray's original noise for every
// noise pattern, including those evaluated through a function: a
// function { pattern { pigment_pattern { agate } } } and f_noise3d both read it
// when the pigment is rendered.  Top: agate through a function; middle: the same
// agate as a plain pigment (the two must match); bottom: f_noise3d.

#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 1 }
#default { finish { ambient 1 diffuse 0 } }
#include "functions.inc"

camera { orthographic location <0, 0, -1> look_at 0 right 1.5 * x up 1.2 * y }

#declare Agate = pigment { agate color_map { [0.4 rgb 0] [0.6 rgb 1] } scale 0.8 }
#declare F_agate = function { pattern { pigment_pattern { Agate } } }

box { <-0.75, 0.2, 0>, <0.75, 0.6, 0.01>
  pigment { function { F_agate(x, y, z) } color_map { [0 rgb <0, 0, 0.3>] [1 rgb <1, 0.9, 0.6>] } } }
box { <-0.75, -0.2, 0>, <0.75, 0.2, 0.01>
  pigment { Agate } }
box { <-0.75, -0.6, 0>, <0.75, -0.2, 0.01>
  pigment { function { f_noise3d(x * 6, y * 6, z * 6) } color_map { [0.3 rgb 0] [0.7 rgb <0.4, 1, 0.4>] } } }

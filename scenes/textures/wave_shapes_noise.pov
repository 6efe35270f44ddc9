// wave_shapes_noise.pov -- wave shaping of a noise pattern: sine, scallop, cubic, poly
//
// Every continuous pattern value goes through `frequency`, `phase` and a wave shape
// before the colour map. Here four quarters of the wall show bozo through sine_wave,
// scallop_wave, cubic_wave and poly_wave 3 (with frequency 2 and a phase), and the
// sphere uses triangle_wave. POV-Ray keeps frequency, phase and the poly exponent in
// single precision.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

#declare M = color_map { [0 rgb <0.05, 0.05, 0.2>] [1 rgb <1, 0.95, 0.7>] }
box { <-5, 0, 1>, <0, 4, 2> pigment { bozo sine_wave frequency 2 color_map { M } scale 0.7 } }
box { <0, 0, 1>, <5, 4, 2> pigment { bozo scallop_wave frequency 1.7 phase 0.3 color_map { M } scale 0.7 } }
box { <-5, -4, 1>, <0, 0, 2> pigment { bozo cubic_wave color_map { M } scale 0.7 } }
box { <0, -4, 1>, <5, 0, 2> pigment { bozo poly_wave 3 frequency 2 phase 0.1 color_map { M } scale 0.7 } }
sphere { <0, -0.3, -1>, 1.2 pigment { granite triangle_wave frequency 3 color_map { M } } }

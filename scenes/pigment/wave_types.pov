// wave_types.pov -- reshaping a pattern with wave types and frequency
//
// Before a pattern value goes into the colour map it can be reshaped.  The
// default `ramp_wave` lets it climb from 0 to 1 and jump back (top strip: a
// saw-tooth from black to white, repeating every unit).  `triangle_wave`
// climbs and then descends again, so there is no jump (middle strip).
// `sine_wave` follows a smooth sine curve, and `frequency 2` repeats the
// pattern twice as often (bottom strip).  All three use the same gradient
// and the same black-to-white map.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-3, 1.6, 0>, <3, 2.2, 0.2> pigment { gradient x color_map { [0 color rgb 0] [1 color rgb 1] } } }
box { <-3, 0.9, 0>, <3, 1.5, 0.2> pigment { gradient x color_map { [0 color rgb 0] [1 color rgb 1] } triangle_wave } }
box { <-3, 0.2, 0>, <3, 0.8, 0.2> pigment { gradient x color_map { [0 color rgb 0] [1 color rgb 1] } sine_wave frequency 2 } }

// pattern_phase.pov -- shifting a pattern with phase
//
// `phase` adds a constant to the pattern value before the colour map is
// applied, which slides the pattern along without moving the object.  Both
// panels show the same blue-white-blue gradient stripes, half a unit wide.
// On the right panel `phase 0.25` shifts every stripe by a quarter of its
// period, so the white lines no longer line up with those on the left.
// Animators use phase with the clock to make patterns move.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-3, 0.2, 0>, <-0.2, 2.4, 0.1> pigment { gradient x color_map { [0 color rgb <0.1, 0.2, 0.6>] [0.5 color rgb 1] [1 color rgb <0.1, 0.2, 0.6>] } scale 0.5 } }
box { <0.2, 0.2, 0>, <3, 2.4, 0.1> pigment { gradient x color_map { [0 color rgb <0.1, 0.2, 0.6>] [0.5 color rgb 1] [1 color rgb <0.1, 0.2, 0.6>] } scale 0.5 phase 0.25 } }

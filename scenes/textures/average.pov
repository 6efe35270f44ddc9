// average.pov -- average: the weighted mean of pigments, normals and textures
//
// The `average` pattern has no value of its own: it mixes all the entries of its map,
// each weighted by its number. The wall averages two crossing gradients in a pigment_map
// and a bumps and ripples normal_map; the sphere averages two whole textures with
// different finishes.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { average pigment_map { [1 gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb 1] }] [2 gradient y color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] }] } }
  normal { average normal_map { [1 bumps 0.6 scale 0.3] [1 ripples 0.8 frequency 4] } }
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  texture { average texture_map { [1 pigment { rgb <0.9, 0.3, 0.1> } normal { bumps 1 scale 0.1 }] [1 pigment { rgb <0.1, 0.4, 0.9> } finish { phong 1 }] } }
  
}

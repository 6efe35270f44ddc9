// wrinkles_dents_pigment.pov -- wrinkles and dents as colour patterns
//
// The normal patterns `wrinkles` and `dents` can also colour a surface. As pigments,
// wrinkles sums ten octaves of noise and dents is noise cubed (so mostly dark with
// bright spots).

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { wrinkles color_map { [0 rgb <0.1, 0.1, 0.1>] [1 rgb <0.9, 0.8, 1>] } scale 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { dents color_map { [0 rgb <0.1, 0, 0.2>] [0.3 rgb <1, 0.5, 0>] [1 rgb 1] } scale 0.4 }
  
}

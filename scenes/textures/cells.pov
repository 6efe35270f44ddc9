// cells.pov -- cells: one random value per unit cube
//
// `cells` gives every unit cube of space one random value, so the surface breaks into
// flat patches of colour. The cubes follow the axes; scaling the pattern changes their
// size.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { cells color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <1, 0.8, 0.3>] } scale 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { cells color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <1, 0.8, 0.3>] } scale 0.6 }
  
}

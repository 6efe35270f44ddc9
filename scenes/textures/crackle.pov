// crackle.pov -- crackle: distance to the nearest random points
//
// `crackle` scatters random points through space (one per unit cube) and measures, at
// every point, the difference between the distances to the two nearest of them. It is 0
// on the borders between cells and grows towards their centres, like cracked mud.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0] [0.1 rgb <0.8, 0.6, 0.4>] [1 rgb <1, 0.9, 0.7>] } scale 0.7 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0] [0.1 rgb <0.8, 0.6, 0.4>] [1 rgb <1, 0.9, 0.7>] } scale 0.7 }
  
}

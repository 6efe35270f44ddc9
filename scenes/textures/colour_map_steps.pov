// colour_map_steps.pov -- colour maps with hard steps and filter/transmit entries
//
// A colour map interpolates linearly between its entries (in all five channels); two
// entries at the same value make a hard edge. This scene uses a map with steps on a
// warped gradient and a map with transmit on the sphere, so the wall shows through parts
// of it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.3 rgb <1, 1, 0>] [0.3 rgb <0, 0.5, 0>] [0.7 rgb <0, 1, 1>] [0.7 rgb <0, 0, 0.5>] [1 rgb 1] } warp { turbulence 0.3 } scale 2 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { granite color_map { [0 rgbt <1, 1, 1, 1>] [0.4 rgbt <1, 0.8, 0.3, 0.6>] [1 rgbt <0.3, 0, 0, 0>] } scale 1.5 }
  
}

// julia_magnet.pov -- julia and magnet fractals
//
// `julia <a, b>, N` iterates the same map as mandel but with a fixed c and the point as
// the start; `magnet 1 mandel N` and `magnet 2 julia <a, b>, N` iterate the magnetism
// formulas, which escape either to infinity or to the point 1. The wall shows a julia
// set, the sphere a magnet set.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { julia <-0.75, 0.12>, 50 color_map { [0 rgb 0] [0.2 rgb <0.2, 0.5, 1>] [1 rgb 1] } scale 2.2 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { magnet 1 mandel 40 color_map { [0 rgb <0.3, 0, 0>] [0.5 rgb <1, 0.8, 0>] [1 rgb 1] } scale 1.5 translate <1.1, -0.3, 0> }
  
}

// warp_black_hole.pov -- warp { black_hole }: pulling the pattern towards a point
//
// A `black_hole` warp pulls the pattern towards its centre inside a given radius,
// strongest near the centre, so a regular checker looks sucked into a drain. `falloff`
// sets how fast the pull fades and `inverse` pushes instead of pulling. `repeat` places
// a black hole in every cell of a grid.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { checker rgb 1 rgb <0.1, 0.2, 0.5> scale 0.5 warp { black_hole <0, 0, 0>, 2.5 falloff 2 strength 1.5 } }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { checker rgb <1, 0.9, 0.5> rgb <0.5, 0, 0> scale 0.25 warp { black_hole <0.5, 0.5, 0>, 0.5 inverse repeat <1, 1, 1> } }
  
}

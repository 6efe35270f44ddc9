// warp_turbulence.pov -- warp { turbulence }: displacing the lookup point with noise
//
// A `warp { turbulence V }` moves every point by a noise-driven offset before the
// pattern is looked up, so any pattern (here a checker on the wall and gradient stripes
// on the sphere) gets wobbly edges. Unlike the plain `turbulence` keyword, a warp takes
// effect in the order it is written among the transforms.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { checker rgb <0.9, 0.9, 0.8> rgb <0.2, 0.3, 0.6> warp { turbulence 0.5 octaves 4 } scale 0.8 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { gradient y color_map { [0 rgb <0.7, 0, 0>] [1 rgb 1] } scale 0.5 warp { turbulence <0.3, 0.6, 0.2> lambda 3 omega 0.4 } }
  
}

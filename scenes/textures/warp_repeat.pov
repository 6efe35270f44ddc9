// warp_repeat.pov -- warp { repeat }: copying a slab of the pattern
//
// `warp { repeat x*W }` takes the slab of the pattern between 0 and W along x and copies
// it side by side; `offset` shifts each copy and `flip` mirrors every other one. Here a
// spherical glow becomes a row of glows on the wall, and the sphere shows flipped copies
// of a gradient.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { spherical color_map { [0 rgb <0.1, 0.1, 0.2>] [1 rgb <1, 0.8, 0.3>] } translate <0.7, 0.5, 0> warp { repeat x*1.4 offset y*0.3 } warp { repeat y*1.6 } }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { gradient x color_map { [0 rgb <0, 0.3, 0>] [1 rgb <0.8, 1, 0.6>] } warp { repeat x*0.6 flip x } }
  
}

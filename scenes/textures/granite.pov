// granite.pov -- granite: six octaves of folded noise
//
// `granite` adds six layers of noise, each twice as fine and half as strong as the one
// before, folding every layer around its middle. The result looks like a grainy stone.
// The colour map turns the value into a speckled grey-pink.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { granite color_map { [0 rgb <0.2, 0.15, 0.15>] [0.4 rgb <0.8, 0.6, 0.55>] [1 rgb 1] } scale 2 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { granite color_map { [0 rgb <0.2, 0.15, 0.15>] [0.4 rgb <0.8, 0.6, 0.55>] [1 rgb 1] } scale 2 }
  
}

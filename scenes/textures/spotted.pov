// spotted.pov -- spotted noise, the same function as bozo with a grey default map
//
// `spotted` evaluates the same noise as bozo, but without a colour map it goes from
// black to white. Here the wall uses that default and the sphere a three-colour map with
// a hard step in the middle.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { spotted scale 0.5 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { spotted color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb <1, 0.8, 0.2>] [0.5 rgb <0.1, 0.3, 0.8>] [1 rgb 1] } scale 0.3 }
  
}

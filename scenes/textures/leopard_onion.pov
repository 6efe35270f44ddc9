// leopard_onion.pov -- leopard spots and onion shells
//
// `leopard` is a sum of sines in x, y and z, squared, giving regular round spots;
// `onion` is the distance from the origin, repeated, giving concentric shells. The wall
// shows leopard, the sphere onion.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { leopard color_map { [0 rgb <1, 0.8, 0.4>] [0.3 rgb <0.3, 0.15, 0>] } scale 0.15 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { onion color_map { [0 rgb <0.1, 0.4, 0.2>] [1 rgb <0.9, 1, 0.7>] } scale 0.3 }
  
}

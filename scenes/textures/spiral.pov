// spiral.pov -- spiral1 and spiral2: arms winding around the z axis
//
// `spiral1 N` makes N arms winding around the z axis like a screw thread; `spiral2 N`
// adds a second family winding the other way, making a checked spiral. The wall uses
// spiral1 with turbulence, the sphere spiral2.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { spiral1 5 turbulence 0.1 color_map { [0 rgb <0.1, 0.1, 0.4>] [1 rgb <1, 0.9, 0.5>] } scale 1.5 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { spiral2 4 color_map { [0 rgb <0.6, 0, 0>] [1 rgb 1] } scale 0.5 }
  
}

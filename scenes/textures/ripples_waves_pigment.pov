// ripples_waves_pigment.pov -- ripples and waves as colour patterns
//
// `ripples` and `waves` add up rings spreading from ten fixed centres near the origin.
// In ripples every ring has the same spacing; in waves each centre has its own spacing
// and strength. Used as pigments they give bands of colour; here the wall uses ripples,
// the sphere waves.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { ripples frequency 3 color_map { [0 rgb <0, 0.2, 0.5>] [1 rgb <0.7, 0.9, 1>] } scale 0.5 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { waves frequency 2 color_map { [0 rgb <0.3, 0, 0>] [1 rgb <1, 0.8, 0.4>] } scale 0.3 }
  
}

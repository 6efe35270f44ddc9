// bozo.pov -- bozo noise with its default colour map and a smooth colour map
//
// `bozo` is POV-Ray's solid noise: a smoothly varying random value between 0 and 1 at
// every point of space, the same every time. Without a colour map bozo uses POV-Ray's
// own default map (white, green, blue and red bands); the sphere uses a smooth two-
// colour map instead. Matching POV-Ray here means reproducing its noise function
// exactly.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { bozo scale 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { bozo color_map { [0 rgb <0.1, 0.2, 0.5>] [1 rgb <1, 0.9, 0.6>] } scale 0.4 }
  
}

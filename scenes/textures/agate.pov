// agate.pov -- agate: a sine of turbulence, with its default map
//
// `agate` runs turbulence (noise added over several octaves) through a sine and sharpens
// it, giving flowing bands like polished agate. The wall uses agate's own default colour
// map, the sphere a stronger `agate_turb` and a custom map.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { agate scale 1.5 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { agate agate_turb 1.6 color_map { [0 rgb <0.3, 0.1, 0>] [0.6 rgb <1, 0.7, 0.3>] [1 rgb 1] } }
  
}

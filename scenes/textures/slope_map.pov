// slope_map.pov -- slope_map: shaping the profile of a pattern normal
//
// A `slope_map` gives, for each pattern value, a height and a slope, and the renderer
// joins them with smooth curves. That lets a gradient normal look like rounded ridges or
// sharp steps. The wall makes ridged stripes, the sphere bumpy rings of an onion
// pattern.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { rgb <0.85, 0.8, 0.7> } normal { gradient x 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 } finish { phong 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { rgb <0.7, 0.8, 0.9> } normal { onion 1 slope_map { [0 <0, 0>] [0.3 <1, 0>] [0.7 <1, 0>] [1 <0, 0>] } scale 0.5 } finish { phong 0.8 phong_size 60 }
  
}

// texture_map.pov -- texture_map: blending whole textures
//
// A `texture_map` blends complete textures (pigment, normal and finish together) by a
// pattern value: each one is lit separately and the results are averaged. The wall
// changes from a dull bumpy texture to a shiny one across a gradient, the sphere uses a
// marble-driven map between a red and a mirror-like finish.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  texture { gradient x texture_map { [0.2 pigment { rgb <0.6, 0.4, 0.2> } normal { bumps 0.8 scale 0.2 }] [0.8 pigment { rgb <0.2, 0.4, 0.8> } finish { phong 1 phong_size 40 }] } scale 4 translate -x*2 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  texture { marble turbulence 0.6 texture_map { [0 pigment { rgb <0.8, 0.1, 0.1> }] [1 pigment { rgb 0.2 } finish { reflection 0.5 specular 0.8 }] } }
  
}

// pigment_pattern.pov -- pigment_pattern: using a pigment's brightness as a pattern
//
// `pigment_pattern { PIGMENT }` turns any pigment into a pattern: its value at a point
// is the grey level of the pigment's colour there. That lets a checker of two greys, or
// a coloured bozo, drive another colour map or a normal.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { pigment_pattern { checker rgb 0.2 rgb 0.8 scale 0.7 } color_map { [0 rgb <0, 0.3, 0>] [0.5 rgb <1, 1, 0.7>] [1 rgb <0.5, 0, 0.3>] } }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { rgb <0.8, 0.8, 0.9> } normal { pigment_pattern { bozo color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 1>] } scale 0.3 } 0.8 }
  
}

// quilted_pigment.pov -- quilted as a colour pattern with its cushion controls
//
// `quilted` measures how far a point is from the centre of its unit cube and bends that
// through a curve set by `control0` and `control1`, giving cushion-like tiles. Used as a
// pigment it is the average size of that offset.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { quilted control0 0 control1 1 color_map { [0 rgb <0.2, 0.2, 0.5>] [0.5 rgb <1, 1, 0.9>] } scale 0.7 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { quilted control0 1 control1 1 color_map { [0 rgb <0.5, 0, 0>] [0.5 rgb <1, 0.9, 0.6>] } scale 0.4 }
  
}

// pigment_map.pov -- pigment_map: blending whole pigments by a pattern
//
// A `pigment_map` is like a colour map whose entries are whole pigments. Here gradient
// stripes on the wall blend between a checker and a bozo pigment, and the sphere blends
// a marble and a plain colour by a spherical pattern. The entries are looked up at the
// same warped point as the outer pattern.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { gradient x pigment_map { [0 checker rgb 1 rgb <0.2, 0.2, 0.6> scale 0.3] [1 bozo color_map { [0 rgb <0.5, 0, 0>] [1 rgb <1, 0.9, 0.5>] } scale 0.3] } scale 4 translate -x*2 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { spherical pigment_map { [0 marble turbulence 0.5 color_map { [0 rgb 1] [1 rgb <0.2, 0.3, 0.2>] }] [1 color rgb <1, 0.5, 0>] } scale 1.5 translate <1.1, -0.3, -1> }
  
}

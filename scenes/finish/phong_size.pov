// phong_size.pov -- Phong highlights
//
// Shiny surfaces show a bright spot where they reflect the light source
// towards the eye.  `phong` sets how bright that spot is and `phong_size`
// how small: the highlight falls off as cos(angle)^phong_size, where the
// angle is between the mirror direction of the light and the view ray.  A
// small phong_size (left, 5) gives a broad, soft glow like dull plastic; the
// default 40 (middle) looks like plastic; a large value (right, 300) gives a
// tiny, sharp spot like polished glass.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 5 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 40 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 300 } }

// no_image_no_reflection.pov -- hiding objects from some rays
//
// Objects can be hidden from particular kinds of rays.  `no_image` hides an
// object from the camera's rays, but it still casts shadows and appears in
// reflections.  `no_reflection` does the opposite: you see the object, but
// mirrors do not.  In front of a large mirror stand a sphere with
// `no_image` (left: you see only its shadow on the floor and its picture in
// the mirror) and a box with `no_reflection` (right: visible, but missing
// from the mirror).

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
box { <-4, 0, 2>, <4, 3, 2.2> pigment { color rgb 0.2 } finish { reflection 0.8 } }
sphere { <-1.5, 1, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } no_image }
box { <0.8, 0, -0.6>, <2.2, 1.4, 0.6> pigment { color rgb <0.3, 0.5, 0.9> } no_reflection }

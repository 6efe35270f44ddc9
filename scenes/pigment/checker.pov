// checker.pov -- the checker pattern is a 3D pattern
//
// `checker` alternates two colours in unit cubes through all of space, not
// just on a flat surface; `scale 0.5` makes the cubes half as big.  An object
// shows the pattern wherever its surface cuts through the cubes.  On the
// floor you see ordinary squares; on the box the squares continue around the
// corners; on the sphere the cube edges make curved lines.  A pattern placed
// in the texture moves with the object, so the rotated box carries its
// squares round with it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.8> color rgb <0.2, 0.3, 0.5> scale 0.5 } }
box { -0.8, 0.8 rotate y*30 translate <-1.6, 0.8, 0> pigment { checker color rgb <0.9, 0.2, 0.2> color rgb 1 scale 0.4 } }
sphere { <1.6, 1, 0>, 1 pigment { checker color rgb <0.2, 0.7, 0.3> color rgb 1 scale 0.5 } }

// planes.pov -- infinite planes
//
// `plane { normal, distance }` is the infinite flat surface of all points P
// with normal.P = distance.  The normal decides which way the plane faces and
// also which side counts as "inside" (the side the normal points away from).
// Here three planes build a corner: a floor (y, 0), a back wall facing the
// camera (-z, -4, i.e. z = 4) and a side wall (x, -3).  Each carries its own
// checker, so you can see how the pattern lies flat on every plane and how
// the two lights throw shadows of the sphere onto both the floor and a wall.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <1, 2.5, -6> look_at <-0.5, 1, 0> right x*image_width/image_height }
light_source { <3, 7, -5> color rgb 0.9 }
light_source { <-1, 3, -6> color rgb 0.35 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
plane { -z, -4 pigment { checker color rgb <0.9, 0.8, 0.6> color rgb <0.6, 0.4, 0.3> } }
plane { x, -3 pigment { checker color rgb <0.6, 0.8, 0.9> color rgb <0.3, 0.4, 0.6> } }

sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.2, 0.2> } finish { phong 0.5 } }

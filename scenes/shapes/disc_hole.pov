// disc_hole.pov -- discs, with and without a hole
//
// `disc { centre, normal, radius, hole_radius }` is a flat circle with no
// thickness, facing the direction `normal`.  An optional fourth number cuts a
// round hole in the middle, making a washer.  Because a disc is infinitely
// thin it is lit on both sides: the side facing away from the light stays in
// its own shadow and shows only the ambient colour.  Look at the ring-shaped
// shadow the washer throws on the floor, and at the tilted disc, seen as an
// ellipse.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

disc { <-1.8, 1.2, 0>, <0, 0.3, -1>, 1 pigment { color rgb <0.9, 0.3, 0.2> } }
disc { <1.6, 1.3, 0>, <0.4, 0.5, -1>, 1, 0.5 pigment { color rgb <0.2, 0.6, 0.9> } }

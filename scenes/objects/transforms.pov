// transforms.pov -- the order of transformations matters
//
// `rotate`, `scale` and `translate` are applied in the order they are
// written, each one to the result of the previous ones.  Both boxes below
// receive the same two transformations -- rotate 45 degrees about y, and move
// 2 units along x -- but in opposite order.  Left (cyan, translate first,
// then rotate): the box is carried round the origin on a circle and ends up
// diagonally behind it.  Right (orange, rotate first): it turns in place and
// then moves straight right.  The small white sphere marks the origin.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 6, -6> look_at <0, 0, 0.5> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { 0, 0.2 pigment { color rgb 1 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> translate x*-2 rotate y*45 pigment { color rgb <0.3, 0.8, 0.9> } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*45 translate x*2 pigment { color rgb <0.95, 0.6, 0.2> } }

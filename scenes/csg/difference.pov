// difference.pov -- difference: carving one shape out of another
//
// `difference { A B C }` keeps what is inside A but outside B and C.  It is an
// intersection of A with the *inverse* of each later shape, so the cut
// surfaces are B's and C's surfaces seen from inside, with their normals
// flipped.  Left: a cube with a sphere scooped out of its top corner, the
// hollow shaded like the inside of a bowl.  Right: a thick disc with a hole
// bored through it by a cylinder, so you can look through the hole at the
// floor behind.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -6.5> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

difference {
  box { -0.9, 0.9 }
  sphere { <0.9, 0.9, -0.9>, 1.1 }
  rotate y*20
  translate <-1.7, 0.9, 0>
  pigment { color rgb <0.9, 0.7, 0.3> }
}
difference {
  cylinder { <0, -0.3, 0>, <0, 0.3, 0>, 1 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.45 }
  rotate x*-60
  translate <1.7, 1.1, 0>
  pigment { color rgb <0.4, 0.6, 0.9> }
}

// clipped_by.pov -- clipping an object open
//
// `clipped_by { shape }` cuts away the parts of an object's *surface* that lie
// outside the clipping shape.  Unlike a difference, no new surface closes the
// cut: the object becomes an open shell and you can look inside it.  Here a
// sphere is clipped by a plane, leaving a bowl; its inside is shown in a
// different colour with `interior_texture`.  A box clipped by the outside
// of a sphere (`inverse`) keeps only its edges and corners: every face gets
// a round hole, and through the holes you see the inside faces of the box.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -6> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }
light_source { <4, 5, -6> color rgb 0.4 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

sphere {
  0, 1
  clipped_by { plane { y, 0.3 } }
  pigment { color rgb <0.9, 0.4, 0.2> }
  interior_texture { pigment { color rgb <0.95, 0.9, 0.4> } }
  rotate x*-25
  translate <-1.5, 1, 0>
}
box {
  -0.8, 0.8
  clipped_by { sphere { 0, 1.05 inverse } }
  pigment { color rgb <0.3, 0.6, 0.9> }
  rotate y*30
  translate <1.6, 0.8, 0>
}

// intersection.pov -- intersection: only what all shapes share
//
// `intersection { A B }` keeps the points that are inside every one of its
// shapes.  The ray tracer finds each shape's surface hits and keeps a hit only
// if that point lies inside all the other shapes.  Left: a box intersected
// with a sphere -- the classic rounded die, flat faces with curved corners.
// Right: two overlapping spheres, leaving the lens-shaped region they have in
// common.  Every visible surface comes from one of the original shapes, each
// keeping its own curvature.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

intersection {
  box { -0.9, 0.9 }
  sphere { 0, 1.2 }
  rotate <20, 35, 0>
  translate <-1.6, 1.1, 0>
  pigment { color rgb <0.9, 0.3, 0.2> }
  finish { phong 0.5 }
}
intersection {
  sphere { <-0.5, 0, 0>, 1 }
  sphere { <0.5, 0, 0>, 1 }
  rotate y*-30
  translate <1.7, 1, 0>
  pigment { color rgb <0.3, 0.7, 0.9> }
  finish { phong 0.5 }
}

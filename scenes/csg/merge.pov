// merge.pov -- merge versus union for transparent objects
//
// `merge` is like `union`, but it also removes the surfaces that lie inside
// the other parts.  For opaque objects that makes no visible difference; for
// glass-like objects it does.  Both figures here are two overlapping
// transparent spheres.  Left, a union: the inner walls are still there, so
// you see a lens-shaped boundary in the middle where each ray passes
// through extra surfaces and picks up extra tint.  Right, a merge: one clean
// outer skin, no inner walls.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2, -6.5> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
plane { -z, -3 pigment { color rgb <0.5, 0.6, 0.8> } }

union {
  sphere { <-0.5, 0, 0>, 0.8 }
  sphere { <0.5, 0, 0>, 0.8 }
  pigment { color rgbt <0.9, 0.4, 0.3, 0.6> }
  translate <-1.7, 1, 0>
}
merge {
  sphere { <-0.5, 0, 0>, 0.8 }
  sphere { <0.5, 0, 0>, 0.8 }
  pigment { color rgbt <0.9, 0.4, 0.3, 0.6> }
  translate <1.7, 1, 0>
}

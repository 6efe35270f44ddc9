// CSG: children in world space, difference inverts later children, texture and flag
// inheritance, inverse on a CSG, clipped_by/bounded_by transformed with the object.
#version 3.7;
#default { finish { ambient 0.2 } }
#declare U = union {
  sphere { 0, 1 }
  box { -1, 1 pigment { rgb x } }
  pigment { rgb y }
  translate x
}
object { U scale 2 no_shadow }
difference { sphere { 0, 1 } sphere { x, 1 } cylinder { -z, z, 0.2 } rotate z*90 }
intersection { plane { y, 0 } sphere { 0, 2 } inverse }
merge { sphere { 0, 1 interior { ior 1.5 } } sphere { x, 1 } interior { ior 1.3 } }
sphere { 0, 1 clipped_by { plane { y, 0 } } translate y*3 }
union { sphere { 0, 1 } }

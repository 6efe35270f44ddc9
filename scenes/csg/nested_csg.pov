// nested_csg.pov -- building a shape from nested CSG operations
//
// CSG operations can be nested: the result of one is a shape like any other
// and can go into the next.  This "nut" is a hexagonal prism made as the
// intersection of three slabs (boxes turned 0, 60 and 120 degrees), then a
// difference bores a hole through it, and a union adds a sphere sitting in
// the hole.  Only the first slab reaches exactly from 0 to 0.6; the others
// are a little taller, because two surfaces in exactly the same place make
// the renderer pick between them at random (so-called coincident surfaces).
// Each surface keeps the texture given at the level where it was
// made, so the sphere has its own colour while the nut shares one.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -5> look_at <0, 0.4, 0> right x*image_width/image_height }
light_source { <-4, 8, -5> color rgb 1 }
light_source { <5, 5, -4> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

union {
  difference {
    intersection {
      box { <-1, 0, -2>, <1, 0.6, 2> }
      box { <-1, -0.1, -2>, <1, 0.7, 2> rotate y*60 }
      box { <-1, -0.1, -2>, <1, 0.7, 2> rotate y*120 }
    }
    cylinder { <0, -1, 0>, <0, 1, 0>, 0.55 }
    pigment { color rgb <0.7, 0.7, 0.75> }
    finish { phong 0.6 }
  }
  sphere { <0, 0.5, 0>, 0.45 pigment { color rgb <0.9, 0.2, 0.2> } finish { phong 0.6 } }
  rotate y*15
}

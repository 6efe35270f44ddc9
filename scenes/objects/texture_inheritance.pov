// texture_inheritance.pov -- which texture a CSG part gets
//
// A texture written on a CSG object applies to every part that has no
// texture of its own; a part that has its own texture keeps it.  This union
// of four spheres has a grey pigment, and two of the spheres bring their
// own: red and blue.  The other two inherit the grey.  The same rule holds
// for differences and intersections, where a cut surface keeps the texture
// of the shape that made it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -6> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
union {
  sphere { <-2.4, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.2, 0.2> } }
  sphere { <-0.8, 0.6, 0>, 0.6 }
  sphere { <0.8, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.3, 0.9> } }
  sphere { <2.4, 0.6, 0>, 0.6 }
  pigment { color rgb 0.6 }
  finish { phong 0.7 }
}

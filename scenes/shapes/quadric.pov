// quadric.pov -- second-degree surfaces written as quadrics
//
// `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }` is the surface
// A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0, and its
// inside is where the left side is negative.  Most quadrics go on for ever, so
// all but the ellipsoid are cut to size with `clipped_by`.  Left: an ellipsoid
// (x² + 4y² + z² = 1), squashed to half height.  Middle left: an open cylinder
// (x² + z² = 0.16) cut by a box, so you see into it.  Middle right: a
// hyperboloid of one sheet (x² - y² + z² = 0.1), the shape of a cooling tower.
// Right: a saddle (2xy = z, which needs the mixed xy term), cut to a ball and
// tilted towards you.  Look at the smooth shading and at the cut edges of the clipped shapes.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-3, 9, -5> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

quadric {
  <1, 4, 1>, <0, 0, 0>, <0, 0, 0>, -1
  scale 0.8 translate <-2.7, 0.4, 0>
  pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.7 }
}

quadric {
  <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.16
  clipped_by { box { <-1, 0, -1>, <1, 1.4, 1> } }
  translate <-0.9, 0, 0>
  pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.7 }
}

quadric {
  <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.1
  clipped_by { box { <-1, -0.8, -1>, <1, 0.8, 1> } }
  translate <0.9, 0.8, 0>
  pigment { color rgb <0.7, 0.2, 0.6> } finish { phong 0.7 }
}

quadric {
  <0, 0, 0>, <2, 0, 0>, <0, 0, -1>, 0
  clipped_by { sphere { 0, 0.8 } }
  rotate x*-60 translate <2.7, 0.9, 0>
  pigment { color rgb <0.3, 0.8, 0.3> } finish { phong 0.7 }
}

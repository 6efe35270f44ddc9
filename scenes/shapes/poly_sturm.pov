// poly_sturm.pov -- polynomial surfaces solved with Sturm sequences
//
// `poly { N, <coefficients> }` is a surface of any degree N up to 35; above
// degree four there is no formula for the roots, so they are found by Sturm
// sequences (counting sign changes and bisecting), which is also what the
// `sturm` keyword asks for on cubics and quartics.  Left: x⁶ + y⁶ + z⁶ = 1, a
// sixth-degree "rounded cube".  Right: the monkey saddle y = x³ - 3xz², a
// `cubic` with `sturm`, cut to a ball with `clipped_by` because it goes on for
// ever.  Look at the flat faces and soft edges of the cube and the three
// valleys of the saddle.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -6.5> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-3, 9, -5> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

poly {
  6,
  <1,
    0, 0, 0,
    0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1>
  scale 0.8 rotate y*30 translate <-1.5, 0.8, 0>
  pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.7 }
}

cubic {
  <1,
    0, 0, 0,
    0, 0, 0, -3, 0, 0,
    0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  sturm
  clipped_by { sphere { 0, 1 } }
  rotate x*-20 translate <1.5, 1.1, 0>
  pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.7 }
}

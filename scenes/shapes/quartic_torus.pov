// quartic_torus.pov -- a torus written as a quartic polynomial
//
// `quartic { <35 coefficients> }` is a fourth-degree surface: the coefficients
// multiply x⁴, x³y, x³z, x³, x²y², ... down to the constant, in POV-Ray's fixed
// order.  This one is (x² + y² + z² + R² - r²)² - 4R²(x² + z²) = 0 with R = 0.9
// and r = 0.3: the same ring as `torus { 0.9, 0.3 }`.  Left: the quartic, solved
// with the closed-form quartic formula.  Middle: the built-in torus, for
// comparison.  Right: the quartic again with `sturm`, stood up so you look
// through the hole.  All three should look the same; look at the highlights
// and the thin edge where rays graze the ring.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -7> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-3, 9, -5> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

#declare Ring = quartic {
  <1,
    0, 0, 0,
    2, 0, 0, 2, 0, -1.8,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 2, 0, 1.44, 0, 0, 0, 0, 1, 0, -1.8, 0, 0.5184>
}

object { Ring translate <-2.3, 0.3, 0> pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.7 } }
torus { 0.9, 0.3 translate <0, 0.3, 0> pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.7 } }
object { Ring sturm rotate x*90 translate <2.3, 1.2, 0.5> pigment { color rgb <0.7, 0.2, 0.6> } finish { phong 0.7 } }

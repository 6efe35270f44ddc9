// crackle_form.pov -- crackle variants: form, metric, offset and solid
//
// crackle's `form` weights the distances to the nearest points differently; `metric`
// chooses how distance is measured (1 is city-block, 2 ordinary); `solid` gives each
// cell one flat value instead. The wall uses form and metric 1, the sphere the solid
// variant.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { crackle form <1, 0, 0> metric 1 offset 0.1 color_map { [0 rgb <0.1, 0.2, 0.1>] [1 rgb <0.6, 1, 0.5>] } scale 0.8 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { crackle solid color_map { [0 rgb <0.2, 0, 0.3>] [1 rgb <1, 0.7, 0.9>] } scale 0.5 }
  
}

// uv_mapping_parametric.pov -- surface coordinates on a parametric surface
//
// A parametric's uv_mapping coordinates are the function parameters (u, v) at the
// hit (the corner of the last subdivided piece of the (u, v) rectangle, within the
// accuracy). A wavy sheet over u, v in [0, 2] x [0, 1.5] carries a checker and a second,
// torus-like tube a gradient with bumps; both read the parameters straight off.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
parametric {
  function { u * 1.6 - 1.6 }
  function { v * 2 - 1.5 }
  function { 0.3 * sin(3 * u) * cos(2 * v) }
  <0, 0>, <2, 1.5>
  contained_by { box { <-1.7, -1.6, -0.5>, <1.7, 1.6, 0.5> } }
  max_gradient 3 accuracy 0.0005
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale 1/8 }
  rotate <-20, 25, 0> translate <-1.1, 0, 0>
}
parametric {
  function { (0.8 + 0.35 * cos(v)) * cos(u) }
  function { 0.35 * sin(v) }
  function { (0.8 + 0.35 * cos(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-1.2, -0.4, -1.2>, <1.2, 0.4, 1.2> } }
  max_gradient 2 accuracy 0.0005
  uv_mapping
  pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale pi }
  rotate <-60, 0, 0> translate <1.8, 0, -1>
}

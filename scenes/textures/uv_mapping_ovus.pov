// uv_mapping_ovus.pov -- surface coordinates on ovus
//
// An ovus is mapped as a sphere centred half the top radius above its bottom sphere's
// centre: u the longitude from +x towards +z, v the latitude from the south pole, as
// seen from that point (not from the middle of the egg). A tall and a squat ovus with
// checkers show where the latitude lines fall.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0.5, -6> look_at <0, 0.4, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
ovus { 1.2, 0.7
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale <1/16, 1/10, 1> }
  rotate <-20, 30, 0> translate <-1.1, -0.3, 0>
}
ovus { 0.6, 1.0
  uv_mapping
  pigment { checker rgb 1, rgb <0.7, 0.1, 0.1> scale <1/12, 1/8, 1> }
  rotate <10, -30, 25> translate <1.7, -0.2, -0.5>
}

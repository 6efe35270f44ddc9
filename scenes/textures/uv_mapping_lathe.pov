// uv_mapping_lathe.pov -- surface coordinates on lathes
//
// On a lathe, uv_mapping's u is the angle about the y axis (0 at +x, turning towards
// +z) and v is (segment + spline parameter) / number of segments, so each segment of
// the outline gets an equal share of v whatever its length, and the parameter (not the
// height) runs along it. A quadratic lathe with unequal segments and a linear one with
// a cap segment carry checkers fine enough to show where each segment's v band sits.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.2, -6> look_at <0, 0.1, 0> angle 50 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
lathe { quadratic_spline 6,
  <0.2, -1.6>, <0.5, -1.5>, <1.6, -0.9>, <1.0, 0.3>, <1.3, 1.5>, <0.4, 1.8>
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale <1/16, 1/12, 1> }
  rotate <-15, 30, 0> translate <-0.9, 0, 0>
}
lathe { linear_spline 5, <0, -1>, <0.8, -1>, <0.5, 0>, <0.9, 1.2>, <0, 1.2>
  uv_mapping
  pigment { gradient y color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } }
  normal { gradient x 0.4 scale 0.125 }
  rotate <-25, 0, 0> translate <1.7, 0.2, -0.8>
}

// uv_mapping_fallback.pov -- uv_mapping on shapes without surface coordinates
//
// Shapes with no coordinates of their own (here a cylinder, a cone and a superellipsoid)
// take POV-Ray's default: the hit point's world x and y, as (u, v, 0). So the checker
// ignores the objects' transforms and depth, and lies as if projected along z in
// world space, on both the object-level and the block-level uv_mapping.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
cylinder { <0, -1, 0>, <0, 1, 0>, 1.1
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale 0.3 }
  rotate <-30, 20, 40> scale 1.2 translate <-1.3, 0, 0>
}
cone { <0, -1, 0>, 1, <0, 1, 0>, 0.2
  pigment { uv_mapping checker rgb 1, rgb <0.7, 0.1, 0.1> scale 0.25 }
  rotate <-40, 0, -20> translate <1.6, 0.6, -1>
}
superellipsoid { <0.3, 0.6>
  uv_mapping
  pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } }
  rotate <30, 40, 0> scale 0.7 translate <1.5, -1.2, -1>
}

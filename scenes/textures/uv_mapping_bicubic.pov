// uv_mapping_bicubic.pov -- surface coordinates on bicubic patches
//
// A bicubic_patch's uv_mapping coordinates are the patch parameters of the hit, the
// texture's u running along each row of control points and v from row to row; with
// uv_vectors the four corners' coordinates are blended bilinearly instead. A type 1
// patch with the default corners, and a type 0 patch with uv_vectors that stretch and
// turn the checker, fill the frame.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
#macro Points()
  <-1.5, -1.5, 0>, <-0.5, -1.5, -1>, <0.5, -1.5, 1>, <1.5, -1.5, 0>,
  <-1.5, -0.5, -1>, <-0.5, -0.5, -2>, <0.5, -0.5, 0>, <1.5, -0.5, 1>,
  <-1.5, 0.5, 1>, <-0.5, 0.5, 0>, <0.5, 0.5, -2>, <1.5, 0.5, -1>,
  <-1.5, 1.5, 0>, <-0.5, 1.5, 1>, <0.5, 1.5, -1>, <1.5, 1.5, 0>
#end
bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4 Points()
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale 1/8 }
  finish { specular 0.3 }
  rotate <10, 20, 0> translate <-1.6, 0, 0>
}
bicubic_patch { type 0 flatness 0.01 u_steps 4 v_steps 4
  uv_vectors <0, 0>, <2, 0.5>, <1.5, 3>, <0, 1>
  Points()
  uv_mapping
  pigment { checker rgb 1, rgb <0.7, 0.1, 0.1> scale 1/4 }
  rotate <-20, -25, 0> translate <1.7, 0, 0>
}

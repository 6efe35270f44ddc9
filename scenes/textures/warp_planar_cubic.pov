// warp_planar_cubic.pov -- planar and cubic warps
//
// `warp { planar }` flattens space onto a plane, so a pattern looked up there is the
// same along the plane's normal; `warp { cubic }` wraps the x-y plane around the faces
// of a cube. The wall shows a planar-warped spherical pattern (stretched along the
// normal), the sphere a cubic-warped checker.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { onion color_map { [0 rgb <0.2, 0, 0.3>] [1 rgb <1, 0.8, 1>] } scale 0.7 warp { planar y, 0.5 } }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { checker rgb 1 rgb <0.1, 0.2, 0.5> scale 0.2 warp { cubic } }
  
}

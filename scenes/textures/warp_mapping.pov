// warp_mapping.pov -- cylindrical, spherical and toroidal warps
//
// The mapping warps wrap a pattern's x-y plane around a shape: `cylindrical` uses the
// angle around an axis and the height, `spherical` longitude and latitude, `toroidal`
// the two angles of a torus. A checker wrapped this way shows the mapping's grid. The
// wall is in three parts, the sphere uses spherical mapping.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

box { <-5, -4, 1>, <-1.6, 4, 2> pigment { checker rgb 1 rgb <0.1, 0.3, 0.6> scale <0.1, 0.5, 1> warp { cylindrical orientation y dist_exp 0.5 } } }
box { <-1.6, -4, 1>, <1.6, 4, 2> pigment { checker rgb 1 rgb <0.6, 0.1, 0.1> scale 0.1 warp { toroidal orientation y major_radius 2 } } }
box { <1.6, -4, 1>, <5, 4, 2> pigment { checker rgb 1 rgb <0.1, 0.5, 0.1> scale <0.05, 0.1, 1> warp { spherical } } }
sphere { <0, -0.3, -1>, 1.2 pigment { checker rgb <1, 0.9, 0.5> rgb <0.3, 0.1, 0.4> scale <0.1, 0.2, 1> warp { spherical orientation y } } }

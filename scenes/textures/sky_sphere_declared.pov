// sky_sphere_declared.pov -- a declared sky sphere with noise pigments, reused and extended
//
// A sky_sphere paints the background with pigments looked up by ray direction. Like
// other items it can be declared once and reused: `sky_sphere { S ... }` copies S and
// adds to it. Here a declared sky of bozo clouds is reused with an extra, partly clear
// granite layer on top and a rotation. A mirror sphere shows more of the sky.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0.5, 0> angle 60 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }

#declare Clouds = sky_sphere {
  pigment { bozo turbulence 0.6 color_map { [0 rgb <0.2, 0.4, 0.9>] [0.6 rgb <0.5, 0.7, 1>] [1 rgb 1] } scale 0.3 }
}
sky_sphere { Clouds
  pigment { granite color_map { [0 rgbt <1, 0.9, 0.8, 1>] [0.5 rgbt <1, 0.9, 0.8, 0.6>] [1 rgbt <1, 0.6, 0.4, 0>] } scale 2 }
  rotate y*30
}
sphere { <0, -0.2, 0>, 1.6 pigment { rgb 0.1 } finish { reflection 0.7 phong 0.8 } }

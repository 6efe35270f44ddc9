// diffuse_backside.pov -- light shining through thin surfaces
//
// `diffuse A, B` (two values) gives a surface a "back side" diffuse term: B
// is how much of the light falling on the far side of the surface shows on
// this side, as with paper or a lamp shade.  The discs here stand between the
// camera and a light behind them.  Left: ordinary diffuse, the side we see
// is in its own shadow and dark.  Middle: diffuse 0.6, 0.3.  Right: diffuse
// 0.6, 0.6 -- the disc glows as if translucent.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <0, 4, 6> color rgb 1 }
light_source { <-6, 6, -8> color rgb 0.2 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
disc { <-2.3, 1.1, 0>, <0, 0, -1>, 1 pigment { color rgb <1, 0.8, 0.5> } finish { diffuse 0.6 } }
disc { <0, 1.1, 0>, <0, 0, -1>, 1 pigment { color rgb <1, 0.8, 0.5> } finish { diffuse 0.6, 0.3 } }
disc { <2.3, 1.1, 0>, <0, 0, -1>, 1 pigment { color rgb <1, 0.8, 0.5> } finish { diffuse 0.6, 0.6 } }

// cylinder_camera.pov -- the cylindrical camera, type 1
//
// `cylinder 1` wraps the film around a vertical cylinder with the camera on
// its axis.  Each column of pixels looks out in its own horizontal
// direction, spread evenly over `angle` (here 180 degrees), while up and down
// work like an ordinary perspective camera.  Squeezing half the world into
// the image width makes everything narrow: the sphere becomes a tall oval,
// and the straight rows of the checker floor bend into a wide arc.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { cylinder 1 location <0, 1.5, -4> look_at <0, 1, 0> angle 180 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

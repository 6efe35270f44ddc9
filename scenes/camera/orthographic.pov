// orthographic.pov -- a camera without perspective
//
// An `orthographic` camera sends all rays parallel to each other, from a flat
// rectangle instead of a point.  Distant objects are not drawn smaller than
// near ones, and parallel lines stay parallel: the checker squares of the
// floor all have the same size, whether near or far.  The width and height
// of that rectangle come from the lengths of the `right` and `up` vectors
// (here 8 units high), so they set how much of the scene is seen.  The rays
// of the bottom rows start below the floor and look past it, so they see the
// sky.  Such views are used for technical drawings and isometric graphics.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 3, -6> look_at <0, 0.8, 0> right x*8*image_width/image_height up y*8 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

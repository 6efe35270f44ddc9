// cylinder_camera3.pov -- the cylindrical camera, type 3
//
// POV-Ray has four cylinder cameras: the cylinder stands upright (types 1
// and 3) or lies on its side (2 and 4), and the rays leave from one point
// (1 and 2) or from points moving along the axis (3 and 4).  In type 3 each
// column still looks in its own horizontal direction over 180 degrees, but
// each row starts at a different height, so all rays in a column are
// parallel.  Compare with cylinder_camera.pov: the sphere and the cylinder
// are now stretched to the full image height and the floor is seen from
// far above at the bottom.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { cylinder 3 location <0, 1.5, -4> look_at <0, 1, 0> angle 180 }
light_source { <4, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> rotate y*20 translate <-2.5, 0, 1> pigment { color rgb <0.3, 0.8, 0.3> } }
cylinder { <2.5, 0, 1>, <2.5, 2, 1>, 0.4 pigment { color rgb <0.3, 0.4, 0.9> } }

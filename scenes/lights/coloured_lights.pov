// coloured_lights.pov -- coloured point lights add up
//
// A `light_source` is by default a point light: it shines equally in all
// directions from one point and casts sharp shadows.  Its colour multiplies
// the surface colour, and the contributions of several lights simply add.
// Here a red, a green and a blue light shine from three sides onto a white
// sphere and a white floor.  Where all three reach, the surface is white;
// each shadow blocks one light, so it takes the colour of the other two
// (cyan, magenta, yellow).  Look at the three coloured shadows and the
// coloured highlights on the sphere.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 6, -3> color rgb <0.8, 0, 0> }
light_source { <0, 6, -4> color rgb <0, 0.8, 0> }
light_source { <4, 6, -3> color rgb <0, 0, 0.8> }

plane { y, 0 pigment { color rgb 1 } }
sphere { <0, 1, 0.5>, 1 pigment { color rgb 1 } finish { phong 0.6 } }

// ambient_diffuse.pov -- ambient and diffuse light
//
// The two basic finish terms.  `diffuse` is the light a matte surface
// scatters evenly in all directions: its strength follows the cosine of the
// angle between the surface normal and the direction to the light, so a
// sphere is brightest where it faces the light and darkens towards its edge.
// `ambient` is a constant stand-in for light bouncing around the room: it is
// added everywhere, even in shadow.  Left: ambient 0, a black shadow side.
// Middle: the defaults (ambient 0.1, diffuse 0.6).  Right: ambient 0.4 and
// diffuse 0.4, a flat, washed-out look.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { ambient 0 diffuse 0.6 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { ambient 0.1 diffuse 0.6 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { ambient 0.4 diffuse 0.4 } }

// torus.pov -- the torus, a quartic surface
//
// `torus { major, minor }` is a ring: a circle of radius `minor` swept around
// the y axis at distance `major`.  Finding where a ray meets it means solving
// a fourth-degree equation, which can have up to four answers -- a ray can go
// in and out of the ring twice.  Left: a ring lying flat.  Middle: one stood
// up with `rotate x*90`, so you look through its hole.  Right: a fat torus
// whose minor radius is almost as large as the major one, so the hole nearly
// closes.  Look at the smooth highlights and at the ring-shaped shadows.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -7> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-3, 9, -5> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

torus { 0.9, 0.25 translate <-2.3, 0.25, 0> pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.7 } }
torus { 0.8, 0.25 rotate x*90 translate <0, 1.05, 0.5> pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.7 } }
torus { 0.6, 0.5 translate <2.3, 0.5, 0> pigment { color rgb <0.7, 0.2, 0.6> } finish { phong 0.7 } }

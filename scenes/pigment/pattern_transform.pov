// pattern_transform.pov -- moving a pattern versus moving the object
//
// Transformations inside a `pigment` move the pattern through space while the
// object stays put; transformations after the texture move object and
// pattern together.  All three boxes are the same box with the same stripes.
// Left: untouched.  Middle: `rotate z*30` inside the pigment -- the box
// stands straight but its stripes are slanted.  Right: `rotate z*30` on the
// whole object -- box and stripes tilt together, so the stripes stay
// parallel to the box edges.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -7> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { color rgb 0.8 } }
#declare Stripes = pigment { gradient x color_map { [0 color rgb <0.9, 0.2, 0.2>] [0.5 color rgb <0.9, 0.2, 0.2>] [0.5 color rgb 1] [1 color rgb 1] } scale 0.4 }
box { <-0.8, 0.2, 0>, <0.8, 1.8, 0.3> pigment { Stripes } translate x*-2.2 }
box { <-0.8, 0.2, 0>, <0.8, 1.8, 0.3> pigment { Stripes rotate z*30 } }
box { <-0.8, -0.8, 0>, <0.8, 0.8, 0.3> pigment { Stripes } rotate z*30 translate <2.2, 1, 0> }

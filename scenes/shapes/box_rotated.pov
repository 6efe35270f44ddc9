// box_rotated.pov -- boxes and rotation
//
// `box { <x1,y1,z1>, <x2,y2,z2> }` is an axis-aligned box given by two
// opposite corners.  To tilt it you do not change the corners: you rotate the
// finished object with `rotate <ax, ay, az>` (degrees, about the x, then y,
// then z axis, all through the origin).  The left box is untouched, the middle
// one is turned 30 degrees about y, and the right one is tipped onto an edge.
// Each face is flat, so it is lit evenly: its brightness depends only on the
// angle between that face and the direction to the light.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.7, 0> right x*image_width/image_height }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.55 } }

box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> translate <-2.3, 0, 0> pigment { color rgb <0.9, 0.6, 0.2> } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> rotate y*30 pigment { color rgb <0.3, 0.7, 0.9> } }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> rotate <45, 0, 35> translate <2.3, 0.85, 0>
      pigment { color rgb <0.8, 0.3, 0.7> } }

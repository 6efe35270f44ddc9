// cylinder_open.pov -- cylinders with and without end caps
//
// `cylinder { base, cap, radius }` is a round rod between two points.  By
// default both ends are closed by flat discs.  The keyword `open` removes the
// caps, leaving a thin tube: you can then look inside it, and its inner wall
// is lit too (from inside, the normal is flipped so the light still shades it
// correctly).  Left: a closed upright cylinder.  Middle: an open tube tilted
// towards the camera so you see into it.  Right: a closed cylinder lying on
// its side, showing a flat circular cap.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <3, 6, -8> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

cylinder { <-2.4, 0, 0>, <-2.4, 1.8, 0>, 0.6 pigment { color rgb <0.9, 0.3, 0.2> } }
cylinder { <0, 0.3, 0.8>, <0, 1.6, -0.6>, 0.7 open pigment { color rgb <0.95, 0.85, 0.3> } }
cylinder { <1.6, 0.5, -0.5>, <3.2, 0.5, 0.5>, 0.5 pigment { color rgb <0.2, 0.5, 0.9> } }

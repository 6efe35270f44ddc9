// max_trace_level.pov -- how deep reflections may go
//
// Two parallel mirrors facing each other reflect each other without end, but
// a ray tracer must stop somewhere.  `max_trace_level` is the largest number
// of times a ray may bounce; a ray that would go deeper gives up and returns
// black.  The red ball stands between two dark mirror walls, and the left
// mirror shows a row of ever more distant copies of it, each one bounce
// deeper.  With `max_trace_level 5` the row stops after a few copies: the
// rays that would show the next ones have run out of bounces.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

camera { location <1.5, 1.5, -5> look_at <-2, 1, 1> right x*image_width/image_height }
light_source { <0, 6, -3> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
plane { x, -2 pigment { color rgb 0.1 } finish { reflection 0.9 diffuse 0.1 } }
plane { x, 2 pigment { color rgb 0.1 } finish { reflection 0.9 diffuse 0.1 } }
sphere { <0, 1, 1>, 0.7 pigment { color rgb <0.9, 0.2, 0.1> } finish { phong 0.5 } }

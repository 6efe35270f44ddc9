// Every modelled primitive with POV-Ray's parse-time canonicalisation.
#version 3.7;
sphere { <1,2,3>, 0.5 }
plane { <0,2,0>, 1 }
box { <1,-1,1>, <-1,1,-1> }
cylinder { 0, y*2, 0.5 open }
cone { 0, 1, y, 0.25 }
torus { 2, 0.5 sturm }
disc { 0, <0,0,2>, 1, 0.5 }
triangle { 0, x, y }
smooth_triangle { 0, <0,0,2>, x, z, y, z }
smooth_triangle { 0, <0,0,2>, x, -z, y, z }
triangle { 0, x, x*2 }
sphere { 0, 1 scale <2,0,1> no_shadow no_image no_reflection off hollow double_illuminate inverse }
text { ttf "timrom.ttf" "Hi" 0.1, 0 pigment { rgb 1 } translate x }
#declare Z = 0;
isosurface { function { x*x + y*y - 1 } contained_by { box { -1, 1 } } #if (Z = 0) max_gradient 2 #end scale 2 }

// metallic_reflection.pov -- coloured reflections of metals
//
// Metals tint what they reflect, just as they tint their highlights.  Inside
// `reflection { ... metallic }` the reflected colour is multiplied by the
// surface colour.  Left: a copper-coloured sphere with ordinary reflection --
// the reflected checker is grey-white.  Middle: the same with metallic
// reflection, the checker looks copper.  Right: metallic reflection and a
// metallic highlight together, with little diffuse: a convincing metal.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.95, 0.55, 0.35> } finish { reflection 0.5 diffuse 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.95, 0.55, 0.35> } finish { reflection { 0.5 metallic } diffuse 0.3 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.95, 0.55, 0.35> } finish { reflection { 0.7 metallic } diffuse 0.1 ambient 0.05 metallic phong 0.8 } }

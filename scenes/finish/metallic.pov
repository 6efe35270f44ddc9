// metallic.pov -- metallic highlights
//
// On plastic the highlight has the colour of the light: white here.  On metal
// it takes the colour of the metal itself.  The `metallic` keyword tints the
// phong and specular highlights with the surface colour (fully at normal
// incidence, less at grazing angles).  Left: a gold-coloured sphere with a
// plain white highlight.  Middle: the same with `metallic`, the highlight
// turns golden.  Right: metallic plus brilliance and a smaller highlight, a
// brushed-brass look.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 0.9 phong_size 30 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 0.9 phong_size 30 metallic } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 0.9 phong_size 80 metallic brilliance 3 } }

// checker_texture.pov -- checker, hexagon and brick choosing whole textures
//
// List patterns can pick whole textures instead of colours: `checker texture {…} texture
// {…}` alternates two complete textures, `hexagon` three, `brick` two (mortar and
// brick). The wall is in three parts; each cell keeps its own finish and normal.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

box { <-5, -4, 1>, <-1.6, 4, 2> texture { checker texture { pigment { rgb <0.9, 0.9, 0.8> } finish { phong 1 } } texture { pigment { rgb <0.2, 0.2, 0.5> } normal { bumps 1 scale 0.1 } } scale 0.6 } }
box { <-1.6, -4, 1>, <1.6, 4, 2> texture { hexagon texture { pigment { rgb <0.8, 0.2, 0.2> } } texture { pigment { rgb <0.2, 0.8, 0.2> } } texture { pigment { granite } } rotate x*90 scale 0.5 } }
box { <1.6, -4, 1>, <5, 4, 2> texture { brick texture { pigment { rgb 0.6 } normal { granite 0.3 } } texture { pigment { rgb <0.6, 0.2, 0.1> } } scale 0.12 } }
sphere { <0, -0.3, -1>, 1.2 texture { checker texture { pigment { rgb <1, 0.8, 0.2> } finish { phong 0.8 } } texture { pigment { bozo scale 0.2 } } scale 0.5 } }

// layered_texture.pov -- stacking textures
//
// Writing several `texture` blocks one after another stacks them like coats
// of paint: the last one is on top, and wherever it is transparent (its
// colour has transmit) the layers below show through.  Here the bottom layer
// is a shiny yellow; the top layer is a striped gradient that is solid blue
// in half of every stripe and fully transparent in the other half.  The
// result is a yellow ball with blue bands -- and the highlight of the bottom
// layer shows only where the yellow is visible.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <0, 1, 0>, 1.2 texture { pigment { color rgb <0.9, 0.8, 0.3> } finish { phong 0.5 } } texture { pigment { gradient y color_map { [0 color rgbt <0.1, 0.3, 0.8, 0>] [0.5 color rgbt <0.1, 0.3, 0.8, 0>] [0.5 color rgbt 1] [1 color rgbt 1] } scale 0.4 } } }

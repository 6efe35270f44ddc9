// ambient_light.pov -- the scene-wide ambient colour
//
// Every finish's `ambient` value is multiplied by the global `ambient_light`
// colour (white by default).  Changing it tints all shadows at once, a quick
// way to suggest the colour of the environment -- blue sky light, a warm
// room.  Here ambient_light is a strong blue and the finishes have ambient
// 0.3, so every side away from the light and every shadow turns blue, while
// the lit sides keep their own colours.

#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.3, 0.5, 1> }

camera { location <0, 3, -7> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <-5, 8, -4> color rgb 1 }

plane { y, 0 pigment { color rgb 0.9 } finish { ambient 0.3 } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <0.9, 0.8, 0.6> } finish { ambient 0.3 } }
box { <0.6, 0, -0.6>, <2, 1.6, 0.8> rotate y*-20 pigment { color rgb <0.9, 0.8, 0.6> } finish { ambient 0.3 } }

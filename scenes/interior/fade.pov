// fade.pov -- light absorbed inside a medium
//
// Thick coloured glass looks darker where it is thicker, because light is
// absorbed along its path inside.  `fade_distance` and `fade_power` in the
// interior switch this on: after travelling fade_distance inside the
// object, light keeps about half of its strength, and `fade_color` sets which
// colour survives.  The glass sphere on the left fades towards blue, the box
// on the right fades towards orange.  Look how the colour deepens where the
// rays go through most glass: in the middle of the sphere, near the back
// faces of the box.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }
background { color rgb <0.7, 0.8, 1> }

plane { y, 0 pigment { checker color rgb 1 color rgb 0.4 } }
sphere { <-1.4, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { phong 0.8 }
  interior { ior 1.3 fade_distance 0.8 fade_power 2 fade_color <0.2, 0.4, 1> }
}
box { <-0.8, 0.05, -0.8>, <0.8, 1.6, 0.8> rotate y*35 translate <1.5, 0, 0.3>
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { phong 0.8 }
  interior { ior 1.3 fade_distance 1 fade_power 1 fade_color <1, 0.5, 0.1> }
}

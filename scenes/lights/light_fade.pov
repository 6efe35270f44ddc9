// light_fade.pov -- light that grows weaker with distance
//
// Real light gets weaker with distance, but by default POV-Ray lights do not:
// a lamp lights a far wall as brightly as a near one.  `fade_distance` and
// `fade_power` switch attenuation on.  The light is multiplied by
// 2 / (1 + (d / fade_distance) ^ fade_power); with power 2 that is the
// physical inverse-square law, and at distance fade_distance the light is
// exactly at its stated strength.  The lamp here hangs low over one end of a
// long floor, so the floor darkens smoothly with distance from the lamp.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0, 2> right x*image_width/image_height }
light_source { <-3, 1.5, -2> color rgb 1 fade_distance 2 fade_power 2 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
plane { -z, -6 pigment { color rgb 0.8 } }
#declare I = 0;
#while (I < 5)
  sphere { <-3 + I * 1.6, 0.4, I * 0.8>, 0.4 pigment { color rgb <0.9, 0.5, 0.2> } }
  #declare I = I + 1;
#end

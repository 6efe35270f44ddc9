// texture_map_normal_warps_stay.pov -- a patterned entry's transform stays for the next
//
// Between two texture_map entries POV-Ray resolves the upper entry first, then the lower
// one. Its list of the patterned textures whose transforms a normal turns through only
// grows while one texture is resolved: when the upper entry is itself a rotated and
// squashed checker texture, the plain lower entry's normal is turned through that
// checker's transform too. Left: a gradient blend of a bumpy-ridged plain texture under
// a rotated checker texture; right: an average whose first entry is a turned checker
// and whose second, plain one carries wavy ridges.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -5> look_at 0 angle 50 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

#declare Turned = texture {
  checker
  texture { pigment { rgb <0.6, 0.8, 0.9> } finish { phong 0.5 } }
  texture { pigment { rgb 1 } finish { phong 0.5 } }
  rotate <30, 60, 10>
  scale <0.5, 0.1, 0.3>
}

sphere { 0, 1.45
  texture {
    gradient x
    texture_map {
      [0.1 pigment { rgb <0.9, 0.8, 0.6> } normal { gradient y 1 sine_wave scale 0.08 } finish { phong 0.5 }]
      [0.9 Turned]
    }
    scale 3 translate -1.5*x rotate 20*z
  }
  translate <-1.45, 0, 0>
}

sphere { 0, 1.45
  texture {
    average
    texture_map {
      [1 Turned]
      [1 pigment { rgb <0.9, 0.7, 0.8> } normal { waves 1 scale 0.08 } finish { phong 0.5 }]
    }
  }
  translate <1.45, 0, 0>
}

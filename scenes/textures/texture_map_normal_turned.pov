// texture_map_normal_turned.pov -- normals inside patterned textures turn with them
//
// The entries of a patterned texture (a texture_map, a checker, a uv-mapped checker, an
// average) are looked up at the point its transform, the object's given after included,
// moved; POV-Ray also turns the entries' normals into that space before perturbing them
// and back after, so their bumps, ripples and ridges follow the rotated and squashed
// pattern rather than the world.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at 0 angle 50 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

#declare Tan = finish { phong 0.5 }

sphere { 0, 1
  texture {
    gradient y
    texture_map {
      [0.5 pigment { rgb <0.9, 0.8, 0.6> } normal { bumps 0.8 scale 0.05 } finish { Tan }]
      [0.5 pigment { rgb <0.6, 0.8, 0.9> } normal { gradient x 0.8 sine_wave scale 0.1 } finish { Tan }]
    }
    scale <1, 0.5, 1>
  }
  rotate <60, 30, 0>
  scale <1.3, 1, 1>
  translate <-1.5, 0.95, 0>
}

sphere { 0, 1
  texture {
    checker
    texture { pigment { rgb <0.9, 0.8, 0.6> } normal { ripples 0.8 scale 0.1 } finish { Tan } }
    texture { pigment { rgb <0.6, 0.8, 0.9> } normal { waves 0.8 scale 0.1 } finish { Tan } }
    scale 0.7
  }
  rotate <-70, 0, 20>
  translate <1.5, 0.95, 0>
}

sphere { 0, 1
  texture {
    uv_mapping checker
    texture { pigment { rgb <0.9, 0.8, 0.6> } normal { bumps 0.8 scale 0.05 } finish { Tan } }
    texture { pigment { rgb <0.6, 0.8, 0.9> } normal { dents 0.8 scale 0.05 } finish { Tan } }
    scale 0.2
  }
  rotate <30, 40, 0>
  translate <-1.5, -1.0, 0>
}

sphere { 0, 1
  texture {
    average
    texture_map {
      [1 pigment { rgb <0.9, 0.8, 0.6> } normal { bumps 0.8 scale 0.05 } finish { Tan }]
      [1 pigment { rgb <0.6, 0.8, 0.9> } normal { wrinkles 0.8 scale 0.1 } finish { Tan }]
    }
    rotate 45*z
  }
  rotate <0, 90, 0>
  scale <1, 1.2, 1>
  translate <1.5, -1.0, 0>
}

// uv_mapping_normal_turned.pov -- a uv-mapped texture's normals turn with the object
//
// Each object has texture { uv_mapping … normal { … } } and is rotated and scaled after
// the texture is given. The uv point ignores those transforms, but they become the
// uv-mapped texture's own transform, and POV-Ray turns the normal into that space before
// perturbing it and back after; so the bumps of the same (u, v) light differently once
// the object turns. Top: bumps on a sphere, ripples on a torus; bottom: wrinkles on a
// box, a bump_map image on a sphere (with a rotate inside the texture too).

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at 0 angle 50 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

sphere { 0, 1
  texture {
    uv_mapping
    pigment { rgb <0.9, 0.8, 0.6> }
    normal { bumps 0.8 scale 0.05 }
    finish { phong 0.5 }
  }
  rotate <60, 30, 0>
  scale <1.3, 1, 1>
  translate <-1.5, 0.95, 0>
}

torus { 0.7, 0.32
  texture {
    uv_mapping
    pigment { rgb <0.6, 0.8, 0.9> }
    normal { ripples 0.8 scale 0.1 }
    finish { phong 0.5 }
  }
  rotate <-70, 0, 20>
  scale 1.2
  translate <1.5, 0.95, 0>
}

box { -0.8, 0.8
  texture {
    uv_mapping
    pigment { rgb <0.8, 0.9, 0.6> }
    normal { wrinkles 0.8 scale 0.05 }
    finish { phong 0.5 }
  }
  rotate <30, 40, 0>
  translate <-1.5, -1.0, 0>
}

sphere { 0, 1
  texture {
    uv_mapping
    pigment { rgb <0.9, 0.7, 0.9> }
    normal { bump_map { png "plasma3.png" } bump_size 3 scale 0.5 }
    finish { phong 0.5 }
    rotate 45*z
  }
  rotate <0, 90, 0>
  scale <1, 1.1, 1>
  translate <1.5, -1.0, 0>
}

// material_map_types.pov -- material_map with map_type 1 (spherical) and 2 (cylindrical)
//
// The palette GIF wraps once around a sphere (left, map_type 1) and around a cylinder
// (right, map_type 2, the image's height along y from 0 to 1), its indices picking six
// textures; indices 6 and 7 wrap to the first two.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1, -7> look_at <0, 0.3, 0> angle 50 right x*4/3 }
light_source { <-5, 8, -10> color rgb 1 }
background { rgb <0.3, 0.35, 0.4> }

#declare Textures = array[6] {
  texture { pigment { rgb <0.9, 0.15, 0.1> } finish { phong 0.5 } },
  texture { pigment { rgb <0.1, 0.7, 0.2> } },
  texture { pigment { rgb <0.1, 0.2, 0.9> } },
  texture { pigment { rgb <0.95, 0.85, 0.2> } },
  texture { pigment { rgb 1 } },
  texture { pigment { rgb 0.15 } }
}

sphere { 0, 1.6
  texture {
    material_map { gif "images/palette.gif" map_type 1
      texture { Textures[0] } texture { Textures[1] } texture { Textures[2] }
      texture { Textures[3] } texture { Textures[4] } texture { Textures[5] }
    }
    rotate y*30
  }
  translate <-1.9, 0.3, 0>
}

cylinder { <0, -1.2, 0>, <0, 1.8, 0>, 1.3
  texture {
    material_map { gif "images/palette.gif" map_type 2
      texture { Textures[0] } texture { Textures[1] } texture { Textures[2] }
      texture { Textures[3] } texture { Textures[4] } texture { Textures[5] }
    }
    scale <1, 3, 1> translate -1.2*y
  }
  translate <1.9, 0, 0.5>
}

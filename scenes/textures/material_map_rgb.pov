// material_map_rgb.pov -- material_map with an image without a palette: red picks
//
// materials.png is an RGB image whose cells have red values 0..11 (of 255) and varied
// green and blue. Without palette indices POV-Ray takes red × 255 as the texture number,
// ignoring green and blue. With four textures, 4 stays on the last and 5..11 wrap modulo
// four. The image is mapped planar onto the front face of a box filling the frame.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6.9282> look_at <0, 0, 0> angle 60 right x*4/3 }
light_source { <5, 6, -10> color rgb 1 }

box { <0, 0, 0>, <1, 1, 1>
  texture {
    material_map { png "images/materials.png"
      texture { pigment { rgb <0.2, 0.3, 0.8> } }
      texture { pigment { rgb <0.9, 0.5, 0.1> } finish { specular 0.5 } }
      texture { pigment { gradient x color_map { [0 rgb 0.2] [1 rgb 1] } scale 0.1 } }
      texture { pigment { rgb <0.2, 0.8, 0.5> } }
    }
  }
  scale <8, 6, 1> translate <-4, -3, 0>
}

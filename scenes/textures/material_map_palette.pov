// material_map_palette.pov -- material_map with a palette image picks textures by index
//
// The GIF's eight palette indices (stripes and squares) pick among five textures, the
// image mapped planar onto a plane filling the frame. Indices past the list wrap as
// POV-Ray's do: index 5 (equal to the count) stays on the last texture, while 6 and 7
// wrap modulo 5 to the second and third. One texture is a checker, looked up at the
// material map's own (scaled) point.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6.9282> look_at <0, 0, 0> angle 60 right x*4/3 }
light_source { <-5, 6, -10> color rgb 1 }

plane { -z, 0
  texture {
    material_map { gif "images/palette.gif"
      texture { pigment { rgb <0.9, 0.15, 0.1> } }
      texture { pigment { rgb <0.1, 0.7, 0.2> } finish { phong 0.6 } }
      texture { pigment { checker rgb <0.1, 0.2, 0.9> rgb 1 scale 0.05 } }
      texture { pigment { rgb <0.95, 0.85, 0.2> } }
      texture { pigment { rgb <0.6, 0.2, 0.7> } finish { ambient 0.4 } }
    }
    scale <8, 6, 1> translate <-4, -3, 0>
  }
}

// material_map_once.pov -- material_map with once: the first texture off the image
//
// The palette PNG is mapped once onto the middle of a plane: outside the unit square
// every point takes the first texture, whatever the image's edge pixels hold. (With
// interpolate, POV-Ray blends the neighbours' indices with weights whose sum rounds
// just below 1 at random points, so the truncated index speckles; not tested here.)

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6.9282> look_at <0, 0, 0> angle 60 right x*4/3 }
light_source { <-5, 6, -10> color rgb 1 }

plane { -z, 0
  texture {
    material_map { png "images/palette.png" once
      texture { pigment { rgb 0.25 } }
      texture { pigment { rgb <0.1, 0.7, 0.2> } }
      texture { pigment { rgb <0.1, 0.2, 0.9> } }
      texture { pigment { rgb <0.95, 0.85, 0.2> } }
      texture { pigment { rgb <0.9, 0.15, 0.1> } }
      texture { pigment { rgb <0.6, 0.2, 0.7> } }
      texture { pigment { rgb 1 } }
      texture { pigment { rgb <0.1, 0.8, 0.8> } }
    }
    scale <6, 4, 1> translate <-3, -2, 0>
  }
}

// texture_map_shadow.pov -- a texture_map mixing clear and opaque textures casts a blended shadow
//
// Light passing through a transparent surface is filtered by its colour. When a
// texture_map mixes a clear and an opaque texture, the shadow lets through the weighted
// mean of what each texture lets through, so the shadow of the sphere on the wall shows
// soft bands where the pattern blends.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

box { <-5, -4, 1>, <5, 4, 2> pigment { rgb 0.9 } }
sphere { <-1.3, 0.6, -0.3>, 1.1
  texture { gradient y texture_map {
      [0.2 pigment { rgbt <1, 0.2, 0.1, 0.9> }]
      [0.8 pigment { rgb <0.1, 0.2, 0.8> } finish { phong 0.5 }]
    } scale 1.2 translate y*0.1 }
}

// normal_no_bump_scale.pov -- no_bump_scale keeps a normal's length through its scale
//
// POV-Ray normalises a normal as it turns it into a pattern's space and back, so a
// pattern scaled down keeps the depth of its bumps. With no_bump_scale it does not:
// the normal keeps the length the (inverse) scale gives it, and the same bumps tilt it
// less where the pattern is scaled down, more where it is scaled up. Top row: bumps
// scaled 0.1 and ripples scaled 3 with the flag on the normal; bottom row: the flag on
// the texture, reaching a normal_map's entries; right column: the same without it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -7> look_at <0, 0, 0> angle 58 right x*image_width/image_height }
light_source { <-5, 8, -10> color rgb 1 }
light_source { <6, -2, -8> color rgb 0.3 }
background { rgb <0.3, 0.35, 0.4> }

#declare Paint = pigment { rgb <0.9, 0.8, 0.6> }
#declare Shine = finish { phong 0.6 specular 0.3 }

sphere { 0, 1
  texture { pigment { Paint } normal { bumps 0.8 scale 0.1 no_bump_scale } finish { Shine } }
  scale <1.5, 0.9, 1> translate <-2.6, 1.2, 0>
}
sphere { 0, 1
  texture { pigment { Paint } normal { ripples 0.8 scale 3 frequency 10 no_bump_scale } finish { Shine } }
  scale <1.5, 0.9, 1> translate <0, 1.2, 0>
}
sphere { 0, 1
  texture { pigment { Paint } normal { bumps 0.8 scale 0.1 } finish { Shine } }
  scale <1.5, 0.9, 1> translate <2.6, 1.2, 0>
}
sphere { 0, 1
  texture {
    no_bump_scale
    pigment { Paint }
    normal { gradient x normal_map { [0.3 bumps 0.9 scale 0.05] [0.7 dents 0.9 scale 0.2] } }
    finish { Shine }
  }
  scale <1.5, 0.9, 1> translate <-1.3, -1.2, 0>
}
sphere { 0, 1
  texture {
    pigment { Paint }
    normal { gradient x normal_map { [0.3 bumps 0.9 scale 0.05] [0.7 dents 0.9 scale 0.2] } }
    finish { Shine }
  }
  scale <1.5, 0.9, 1> translate <2.0, -1.2, 0>
}

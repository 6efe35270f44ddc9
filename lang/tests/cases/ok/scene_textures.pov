// Textures: layering (top first), pigment/finish modifying the plain texture, transforms
// moving attached textures only, identifiers, finish items and legacy finish ior.
#version 3.7;
#declare Red = rgb <1,0,0>;
#declare P = pigment { checker Red scale 0.5 }
#declare F = finish { phong albedo 0.5 phong_size 20 specular 0.5 roughness 0.01 metallic }
#declare T = texture { pigment { P } finish { F } } texture { pigment { rgbf <0,0,1,0.5> } }
sphere { 0, 1 texture { T translate x } texture { pigment { Red } } }
sphere { 0, 1 pigment { hexagon } scale 2 finish { diffuse albedo 0.8, 0.2 brilliance 3 } }
plane { y, 0 pigment { brick rgb 1 brick_size <1,2,3> mortar 0.1 } }
box { 0, 1 pigment { gradient <0,2,0> color_map { [0 rgb 0] [0.5 Red] [1 rgb 1] } } }
sphere { 0, 1 finish { reflection { 0.5 fresnel falloff 2 exponent 0.5 metallic } ior 1.5 } }
sphere { 0, 1 finish { reflection rgb <0.1,0.2,0.3> irid { 0.3 thickness 0.2 turbulence 0.1 } emission 0.5 ambient rgb <0.1,0.2,0.3> conserve_energy crand 0.1 } }
sphere { 0, 1 pigment { marble turbulence 0.5 octaves 3 color_map { [0 Red] [1 rgb 1] } sine_wave frequency 2 } normal { bumps 0.4 scale 0.2 } }
sphere { 0, 1 material { texture { pigment { Red } } interior { ior 1.33 fade_distance 2 fade_power 1001 fade_color <1,0,0> } } }
sphere { 0, 1 interior_texture { pigment { rgb 1 } } pigment { rgb 0.5 quick_color rgb 1 } }

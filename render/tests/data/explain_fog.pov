// A scene for `povrs explain` with fog: a glass ball reflecting and refracting a
// checkered floor through a constant fog and a ground fog, so the ray tree lists a fog
// term on every ray and still adds up to the pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 1, -5> look_at <0, 0, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.6> }
fog { distance 8 rgb <0.8, 0.7, 0.6> }
fog { fog_type 2 distance 3 fog_offset 0 fog_alt 0.5 rgbf <0.5, 0.6, 0.9, 0.3> }
plane { y, -1 pigment { checker rgb 1, rgb <0.3, 0, 0> } finish { reflection 0.2 } }
sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { reflection 0.1 } interior { ior 1.5 } }

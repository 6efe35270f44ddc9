// total_internal_reflection.pov -- rays trapped inside dense glass
//
// When a ray inside glass meets the surface at a shallow enough angle, Snell's
// law has no solution: the ray cannot leave and is reflected back inside
// completely.  This is total internal reflection, what makes diamonds sparkle
// and keeps light inside optical fibres.  The cube has a high ior (2.2) and is
// turned so that many rays hit its inner faces at steep angles; those parts
// look like mirrors showing the floor and the inside of the cube again, and
// some rays bounce until `max_trace_level` stops them.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 1.5, -5> look_at <0, 0.8, 0> right x*image_width/image_height }
light_source { <2, 8, -6> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }

plane { y, -1 pigment { checker color rgb 1 color rgb 0.2 } }
box { -0.9, 0.9 rotate <30, 40, 0> translate <0, 0.8, 0>
  pigment { color rgbf <0.95, 1, 0.95, 0.95> }
  interior { ior 2.2 }
}

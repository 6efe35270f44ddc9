// nested_glass.pov -- an air bubble inside a glass ball
//
// A ray tracer must remember which material a ray is travelling through, so
// that it uses the right pair of ior values each time the ray crosses a
// surface.  Here a glass sphere (ior 1.5) contains a smaller sphere of air
// (ior 1.0).  When a ray enters the bubble it goes from glass into air, which
// bends it the other way: the bubble works like a diverging lens and shows a
// small, upright picture of the floor, unlike the upside-down image the
// glass ball gives around it.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera { location <0, 1, -5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <2, 8, -6> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }

plane { y, -1 pigment { checker color rgb 1 color rgb 0.2 scale 0.5 } }
sphere { <0, 0.6, 0>, 1.4
  pigment { color rgbt <1, 1, 1, 0.95> }
  finish { phong 0.9 }
  interior { ior 1.5 }
}
sphere { <0, 0.6, 0>, 0.7
  pigment { color rgbt <1, 1, 1, 1> }
  interior { ior 1.0 }
}

// normal_facets.pov -- facets: the surface cut into flat faces
//
// `facets` replaces the normal by that of a flat face chosen from random points around
// the hit, so smooth curves look cut like a gem. It only exists as a normal and looks
// best on curved surfaces; `size` sets how fine the cut is.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { rgb <0.85, 0.8, 0.7> } normal { facets size 0.3 } finish { phong 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { rgb <0.7, 0.8, 0.9> } normal { facets coords 0.5 } finish { phong 0.8 phong_size 60 }
  
}

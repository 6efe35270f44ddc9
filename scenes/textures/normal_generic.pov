// normal_generic.pov -- ordinary patterns used as normals: sampled slopes
//
// Any pattern can be a normal. POV-Ray then evaluates it at four points of a small
// tetrahedron around the hit and tilts the normal towards where the pattern is lower.
// The wall uses granite, the sphere marble with turbulence; `accuracy` changes the size
// of that tetrahedron.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { rgb <0.85, 0.8, 0.7> } normal { granite 0.4 scale 2 } finish { phong 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { rgb <0.7, 0.8, 0.9> } normal { marble 1 turbulence 0.5 accuracy 0.04 scale 0.5 } finish { phong 0.8 phong_size 60 }
  
}

// normal_map.pov -- normal_map: blending normals by a pattern
//
// A `normal_map` picks or blends whole normals by a pattern value, the way a colour map
// blends colours. Here a gradient switches from bumps to ripples across the wall, and a
// checker chooses between wrinkles and a smooth surface on the sphere.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { rgb <0.85, 0.8, 0.7> } normal { gradient x normal_map { [0.3 bumps 0.8 scale 0.2] [0.7 ripples 0.8 frequency 5] } scale 3 translate -x*1.5 } finish { phong 0.6 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { rgb <0.7, 0.8, 0.9> } normal { checker normal { wrinkles 1 scale 0.3 } normal { dents 0 } scale 0.5 } finish { phong 0.8 phong_size 60 }
  
}

// noise_generator.pov -- the three noise generators, chosen per pattern
//
// POV-Ray has three noise functions: generator 1 (the original, with visible flat
// spots), 2 (the default, rescaled to use the whole 0..1 range) and 3 (Perlin's improved
// noise). A pattern can choose its own with `noise_generator`. The wall is split: left
// half generator 1, right half generator 3; the sphere uses the scene default.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

box { <-5, -4, 1>, <0, 4, 2>
  pigment { bozo noise_generator 1 color_map { [0 rgb 0] [1 rgb <1, 0.9, 0.5>] } scale 0.5 }
}
box { <0, -4, 1>, <5, 4, 2>
  pigment { bozo noise_generator 3 color_map { [0 rgb 0] [1 rgb <0.5, 0.9, 1>] } scale 0.5 }
}
sphere { <0, -0.3, -1>, 1.2
  pigment { granite color_map { [0 rgb 0] [1 rgb 1] } scale 2 }
}

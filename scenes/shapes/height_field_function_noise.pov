// height_field_function_noise.pov -- a function height field uses the scene's noise
//
// height_field { function W, H { pigment { ... } } } samples its function once,
// when the scene is built.  Noise patterns in it follow
// global_settings { noise_generator }: here generator 1, POV-Ray's original noise,
// whose hills differ from the default generator's.  Seen from straight above,
// coloured by height, so the picture is the sampled function itself.

#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 1 }

camera { orthographic location <0, 5, 0> look_at 0 right 2.4*x up 1.8*z }

height_field {
  function 100, 100 { pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } }
  translate <-0.5, 0, -0.5>
  scale <2, 0.4, 2>
  pigment { gradient y color_map { [0 rgb <0.2, 0.4, 0.8>] [1 rgb <1, 0.9, 0.6>] } scale 0.4 }
  finish { ambient 1 diffuse 0 }
}

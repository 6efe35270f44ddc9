// marble_turbulence.pov -- marble with turbulence: x plus noise, through a triangle wave
//
// `marble` is simply the x coordinate, repeated by a triangle wave, so without
// turbulence it makes straight stripes. Adding `turbulence` bends the stripes with
// noise, which is what makes it look like marble. The wall uses the default octaves, the
// sphere changes octaves, omega and lambda.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { marble turbulence 0.8 color_map { [0 rgb <0.9, 0.9, 0.85>] [0.8 rgb <0.5, 0.5, 0.6>] [1 rgb <0.1, 0.1, 0.2>] } scale 1.5 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { marble turbulence <1.2, 0.4, 0.4> octaves 3 omega 0.7 lambda 2.5 color_map { [0 rgb <0.2, 0.6, 0.3>] [1 rgb <0.9, 1, 0.9>] } scale 0.8 }
  
}

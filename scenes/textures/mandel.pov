// mandel.pov -- mandel: the Mandelbrot set with its default map and exterior/interior types
//
// `mandel N` iterates z = z*z + c on the x-y plane (c is the point) up to N times.
// Points that escape get a value from how fast they escaped (the exterior type), points
// that never escape a value from the interior type. The wall uses mandel's own default
// colour map; the sphere uses exponent 3 and other exterior/interior colourings.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { mandel 40 scale 1.6 translate x*0.7 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { mandel 30 exponent 3 exterior 6, 0.5 interior 1, 1 color_map { [0 rgb <0, 0, 0.3>] [0.5 rgb <1, 0.5, 0>] [1 rgb 1] } }
  
}

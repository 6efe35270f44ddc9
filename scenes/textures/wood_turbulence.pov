// wood_turbulence.pov -- wood: rings around the z axis bent by vector turbulence
//
// `wood` is the distance from the z axis, so it draws concentric rings; its default wave
// is a triangle wave. Turbulence shakes the rings so they look like the grain of a log.
// The wall is rotated so we look at the rings from the side, the sphere shows them end-
// on.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

// The wall: a box face seen head-on, filling the frame.
box { <-5, -4, 1>, <5, 4, 2>
  pigment { wood turbulence 0.05 scale 0.4 rotate y*75 }
  
}
// A sphere in front of it shows the same idea on a curved surface.
sphere { <1.1, -0.3, -1>, 1.2
  pigment { wood turbulence <0.1, 0.2, 0.3> color_map { [0 rgb <0.9, 0.6, 0.3>] [1 rgb <0.4, 0.2, 0.05>] } scale 0.2 }
  
}

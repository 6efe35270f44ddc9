// sky_sphere.pov -- a sky painted on an infinitely large sphere
//
// `sky_sphere` gives every ray that escapes the scene a colour taken from a
// pigment, looked up by the ray's *direction* only.  So the sky never gets
// closer or farther when the camera moves, like the real sky.  A `gradient y`
// pigment makes the classic sky: white at the horizon (direction y = 0) to
// deep blue straight up (y = 1).  Several pigments can be layered; here a
// second one adds a half-transparent red grid of checkers, showing how the
// sky pattern wraps around the camera.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -6> look_at <0, 2, 0> right x*image_width/image_height angle 90 }
light_source { <-3, 8, -6> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 color rgb 1] [1 color rgb <0.1, 0.3, 0.8>] } }
  pigment { checker color rgbt <1, 0, 0, 0.5> color rgbt 1 scale 0.2 }
}

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <0, 1, 0>, 1 pigment { color rgb 0.8 } finish { reflection 0.6 diffuse 0.3 } }

// cylinder_light.pov -- a light in a tube
//
// A `cylinder` light is like a spotlight whose cone has been straightened into
// a tube: everything within distance `radius` of the line from the light to
// `point_at` is fully lit, and the light fades out towards `falloff`.  The
// lit patch therefore keeps the same width however far it travels, like a
// laser beam or a sunbeam through a window.  Here it comes in at an angle,
// so the lit patch on the floor is a stretched ellipse, and the sphere inside
// the tube throws a shadow along it.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -8> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-3, 5, -3> color rgb 1 cylinder point_at <0, 0, 0> radius 1.5 falloff 2 tightness 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
sphere { <-1.2, 1.6, -1.2>, 0.5 pigment { color rgb <0.9, 0.8, 0.2> } }

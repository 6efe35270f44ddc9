// camera_transform.pov -- moving the camera like an object
//
// A camera can be transformed like any object: `rotate` and `translate` after
// its other settings move it through the scene, keeping its view relative to
// itself.  This camera is first set up looking at the origin from the front,
// then `rotate y*60` swings it 60 degrees round the y axis, so the same
// scene is seen from the side: the row of spheres that runs left to right
// from the front now recedes into the distance.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -8> look_at <0, 0.5, 0> right x*image_width/image_height rotate y*60 }
light_source { <-4, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { <-3, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.2, 0.2> } }
sphere { <-1, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.7, 0.2> } }
sphere { <1, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.8, 0.3> } }
sphere { <3, 0.6, 0>, 0.6 pigment { color rgb <0.2, 0.4, 0.9> } }

// camera_in_water.pov -- a camera that starts inside a transparent object
//
// A ray's ior bookkeeping starts with the objects that contain the camera.
// Here the camera sits inside a large water sphere (ior 1.33) that reaches
// below the floor.  Rays to the far scene first meet the sphere from inside
// and go from water into air, bending at the wall.  The floor close to the
// camera is inside the water too, so those rays reach it without crossing
// the wall; look for the curved seam near the bottom of the image where the
// checker squares jump, which is where the sphere's wall meets the floor.

#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 1, -1> look_at <0, 1, 3> right x*image_width/image_height }
light_source { <3, 8, -5> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }

plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 1, 0>, 3 pigment { color rgbf <0.9, 0.95, 1, 0.95> } interior { ior 1.33 } }
sphere { <0.8, 1, 5>, 1 pigment { color rgb <1, 0.3, 0.2> } }

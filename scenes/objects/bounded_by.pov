// bounded_by.pov -- bounding boxes: speed without changing the picture
//
// Testing a ray against a complicated object is expensive.  `bounded_by`
// wraps it in a simple shape; a ray that misses the simple shape cannot hit
// the object, so the expensive test is skipped.  A correct bound never
// changes the image.  Here a union of many small spheres (a ring of beads) is
// bounded by a box around it.  POV-Ray also builds its own bounding hierarchy
// automatically, so manual bounds matter mostly for complex CSG.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-3, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
union {
  #declare I = 0;
  #while (I < 24)
    sphere { <1.5, 0.25, 0>, 0.22 rotate y*I*15 }
    #declare I = I + 1;
  #end
  pigment { color rgb <0.3, 0.6, 0.9> }
  finish { phong 0.6 }
  bounded_by { box { <-1.8, 0, -1.8>, <1.8, 0.5, 1.8> } }
}

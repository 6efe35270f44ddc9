// union.pov -- union: several shapes treated as one object
//
// `union { A B C ... }` groups shapes into one object.  Nothing is cut away:
// every part is still drawn, including surfaces that lie inside another part.
// The benefit is that the group can be textured, moved and rotated as one.
// Here a snowman-like figure of three spheres and a cylinder hat gets one
// pigment and one `rotate`, and the whole figure tilts together.  Compare
// with merge.pov, where the difference between union and merge becomes
// visible through transparency.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 1.3, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -5> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

union {
  sphere { <0, 0.8, 0>, 0.8 }
  sphere { <0, 1.9, 0>, 0.55 }
  sphere { <0, 2.7, 0>, 0.38 }
  cylinder { <0, 2.95, 0>, <0, 3.4, 0>, 0.25 }
  pigment { color rgb <0.9, 0.85, 0.7> }
  finish { phong 0.4 }
  rotate z*-12
  translate x*-0.3
}

// cone_caps.pov -- cones and truncated cones
//
// `cone { base, base_radius, cap, cap_radius }` joins two circles of
// different size.  A cap radius of 0 gives a pointed cone; any other value a
// truncated cone (a "frustum", like a lamp shade).  As with cylinders, `open`
// removes the flat end discs.  The slanted side catches the light at a
// different angle from a cylinder's wall, so its shading runs from bright on
// the side facing the light to dark away from it.  Left: a pointed cone.
// Middle: a closed frustum standing on its wide end.  Right: an open lamp
// shade, narrow end up, so you can see its inside.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -6> color rgb 0.3 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

cone { <-2.4, 0, 0>, 0.8, <-2.4, 2, 0>, 0 pigment { color rgb <0.9, 0.4, 0.1> } }
cone { <0, 0, 0>, 0.9, <0, 1.4, 0>, 0.4 pigment { color rgb <0.3, 0.8, 0.4> } }
cone { <2.4, 0.2, 0>, 0.9, <2.4, 1.6, 0>, 0.35 open pigment { color rgb <0.9, 0.9, 0.6> } }

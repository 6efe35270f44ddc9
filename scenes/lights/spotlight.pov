// spotlight.pov -- spotlights: a cone of light
//
// A `spotlight` shines from its position towards `point_at`.  Inside the
// cone of half-angle `radius` it is at full strength; between `radius` and
// `falloff` it fades to nothing; `tightness` makes that fade softer or
// harder.  Outside `falloff` the light adds nothing and only the ambient
// colour is left.  Left: a narrow, hard-edged spot.  Right: a wide spot with
// a long, soft fade.  Look at the bright pools of light on the floor and how
// their edges differ.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 6, -8> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-2.5, 6, -1> color rgb 1 spotlight point_at <-2.5, 0, 0> radius 10 falloff 14 tightness 0 }
light_source { <2.5, 6, -1> color rgb 1 spotlight point_at <2.5, 0, 0> radius 5 falloff 30 tightness 10 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
sphere { <-2.5, 0.5, 0>, 0.5 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <2.5, 0.5, 0>, 0.5 pigment { color rgb <0.2, 0.4, 0.9> } }

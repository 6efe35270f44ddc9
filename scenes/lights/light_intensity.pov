// light_intensity.pov -- light colours brighter than white
//
// A light's colour is also its strength, and nothing stops it from going
// above 1: `color rgb 2` is twice as bright as white.  Surfaces facing such a
// light get more than their full colour and the image clips each channel at 1,
// while surfaces lit at a slant stay in range.  Left: a sphere under a light
// of strength 0.5.  Right: the same under strength 2, in a separate pool of
// light (both are spotlights).  The right sphere's lit side turns a flat,
// pale orange because its red channel is clipped at 1, and its pool of
// light on the floor is much brighter.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -7> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <-2, 6, -2> color rgb 0.5 spotlight point_at <-2, 0, 0> radius 15 falloff 20 }
light_source { <2, 6, -2> color rgb 2 spotlight point_at <2, 0, 0> radius 15 falloff 20 }

plane { y, 0 pigment { checker color rgb 0.6 color rgb 0.3 } }
sphere { <-2, 0.8, 0>, 0.8 pigment { color rgb <0.8, 0.4, 0.2> } }
sphere { <2, 0.8, 0>, 0.8 pigment { color rgb <0.8, 0.4, 0.2> } }

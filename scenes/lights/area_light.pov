// area_light.pov -- soft shadows from an area light
//
// Real lamps are not points, so real shadows have soft edges: from some
// points on the floor only part of the lamp is hidden (the penumbra).  An
// `area_light` spreads the light over a grid of point lights, here 6 by 6
// lamps over a 2 by 2 square; each shadow ray goes to one of them and the
// results are averaged.  The shadow is darkest right under the object
// (umbra) and fades out over a band that grows with the distance between
// object and floor: compare the low sphere with the floating one.  Without
// `adaptive` every one of the 36 lamps is tested, which is slow but exact.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 5, -8> look_at <0, 0.5, 0> right x*image_width/image_height }
light_source { <0, 6, -2> color rgb 1 area_light x*2, z*2, 6, 6 }

plane { y, 0 pigment { color rgb 0.9 } }
sphere { <-1.5, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <1.5, 2, 0>, 0.6 pigment { color rgb <0.2, 0.5, 0.9> } }

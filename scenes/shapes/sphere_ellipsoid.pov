// sphere_ellipsoid.pov -- spheres, and what scaling does to them
//
// A sphere is given by its centre and radius: `sphere { <x, y, z>, r }`.  The
// ray tracer finds where a ray meets it by solving a quadratic equation, so
// the outline is a perfect circle at any distance.  Transformations act on
// the whole shape: `scale <2, 0.6, 1>` stretches a sphere into an ellipsoid.
// Look at the three shapes: a round red ball, a flattened green "lozenge"
// and a tall blue egg.  The highlight (phong) moves over each surface the way
// the surface normal turns, and every shadow on the floor is the shape seen
// from the light.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }

sphere { <-2.2, 1, 0>, 1 pigment { color rgb <0.9, 0.2, 0.15> } finish { phong 0.6 } }
sphere { 0, 1 scale <1.1, 0.45, 0.8> translate <0, 0.45, -0.5>
         pigment { color rgb <0.2, 0.8, 0.3> } finish { phong 0.6 } }
sphere { 0, 1 scale <0.6, 1.3, 0.6> translate <2.2, 1.3, 0>
         pigment { color rgb <0.2, 0.3, 0.9> } finish { phong 0.6 } }

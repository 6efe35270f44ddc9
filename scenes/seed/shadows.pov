// shadows.pov -- cast shadows
//
// A ray tracer finds out whether a point is lit by asking a simple question:
// "if I walk from this point straight towards the light, do I bump into
// anything on the way?"  That walk is the *shadow ray*.  If it hits an object
// before it reaches the light, the point is in shadow for that light and only
// the ambient part of the colour is left; if it gets through, the light adds
// its diffuse and highlight terms.
//
// This scene has two point lights, so every object throws two shadows onto
// the checker floor.  Where both shadows overlap the floor gets darkest:
// neither light can see it.  Where only one shadow falls, the floor is lit by
// the other light alone.  Point lights are infinitely small, so the shadow
// edges are perfectly sharp.  Notice too that a shadow from one object can
// fall on another object, not only on the floor: the small sphere sits partly
// in the shadow of the big one.

#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light White }

camera {
  location <0, 4.2, -7.5>
  look_at  <0, 0.8, 0>
  angle 50
  right x*image_width/image_height
}

// A bright key light high on the left and a weaker fill light on the right.
light_source { <-6, 9, -4> color rgb <0.9, 0.9, 0.85> }
light_source { < 7, 6, -6> color rgb <0.45, 0.45, 0.5> }

plane {
  y, 0
  pigment { checker color White color rgb <0.35, 0.45, 0.6> }
  finish { ambient 0.12 diffuse 0.8 }
}

// The big red sphere throws the widest shadows.
sphere {
  <-1.3, 1.2, 0.6>, 1.2
  pigment { color rgb <0.85, 0.15, 0.1> }
  finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 40 }
}

// A small yellow sphere standing in part of the big sphere's shadow.
sphere {
  <0.15, 0.45, 1.7>, 0.45
  pigment { color Yellow }
  finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 40 }
}

// A green box turned a little so its shadow is a slanted shape.
box {
  <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  pigment { color rgb <0.2, 0.7, 0.3> }
  finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 40 }
  rotate y*30
  translate <1.9, 0, 0.3>
}

// A tiny sphere floating above the floor: its shadow is detached from it.
sphere {
  <-0.5, 0.9, -2.6>, 0.3
  pigment { color rgb <0.3, 0.4, 0.95> }
  finish { ambient 0.12 diffuse 0.75 phong 0.4 phong_size 40 }
}

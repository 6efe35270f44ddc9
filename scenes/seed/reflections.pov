// reflections.pov -- mirror reflection
//
// When a ray hits a shiny surface, the ray tracer does not stop there: it
// sends a second ray off in the mirror direction (angle out = angle in, on
// the other side of the surface normal) and asks what *that* ray sees.  The
// colour it brings back is mixed into the surface colour; `reflection 0.75`
// means 75 % of the reflected picture is added.
//
// Because the reflected ray can hit another mirror and spawn a third ray,
// and so on, the spheres show each other, and inside those reflections you
// can see the spheres again, smaller each time.  `max_trace_level` caps how
// many bounces deep this goes: past that depth the ray gives up and returns
// black.  With three spheres close together you can count the nested images.
// The checker floor appears bent on each sphere because a curved mirror
// squeezes the world into a small, distorted picture.

#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 ambient_light White }

camera {
  location <0, 3.6, -8>
  look_at  <0, 0.9, 0.7>
  angle 52
  right x*image_width/image_height
}

light_source { <-5, 8, -6> color rgb 1 }
light_source { < 6, 5, -3> color rgb 0.35 }

#declare R = 1.0;

plane {
  y, 0
  pigment { checker color rgb <0.9, 0.9, 0.9> color rgb <0.1, 0.1, 0.12> }
  finish { ambient 0.1 diffuse 0.8 reflection 0.1 }
}

// A back wall so reflections have something other than black to show.
plane {
  -z, -6
  pigment { color rgb <0.35, 0.55, 0.8> }
  finish { ambient 0.25 diffuse 0.6 }
}

// The spheres are mostly mirror (reflection 0.75), with a hint of their own
// colour from a weak diffuse term and a sharp specular highlight.
sphere {
  <-1.1, R, 0>, R
  pigment { color rgb <1, 0.55, 0.5> }
  finish { ambient 0 diffuse 0.15 reflection 0.75 specular 0.8 roughness 0.002 }
}
sphere {
  <1.1, R, 0>, R
  pigment { color rgb <0.5, 1, 0.6> }
  finish { ambient 0 diffuse 0.15 reflection 0.75 specular 0.8 roughness 0.002 }
}
sphere {
  <0, R, 1.9>, R
  pigment { color rgb <0.6, 0.7, 1> }
  finish { ambient 0 diffuse 0.15 reflection 0.75 specular 0.8 roughness 0.002 }
}

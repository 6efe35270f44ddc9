// four_balls.pov -- transmission and refraction
//
// A glass ball lets light through, but it bends every ray that enters or
// leaves it.  How strongly depends on the material's index of refraction
// (ior): light slows down inside the glass by that factor, and Snell's law
// turns the slowdown into a change of direction.  The ray tracer follows the
// bent ray through the ball and out of the other side, then looks at what it
// hits there; that is why each ball shows a small, upside-down picture of the
// checker pattern behind it -- the ball works like a lens.
//
// The four balls are identical except for their ior, from left to right:
//   1.333  water   -- a weak lens: the picture behind is only mildly bent;
//   1.5    glass   -- the familiar "crystal ball" look;
//   2.5    about as dense as diamond -- the picture shrinks a lot;
//   4      far beyond any real clear material -- the picture shrinks to a
//          small patch in the middle, and the rim shows a squeezed, dark view
//          of the floor and the shadowed space around the ball.
// A checker wall behind and a checker floor below make the bending easy to
// see: straight lines of squares become curved inside the balls.

#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 10 ambient_light White }

camera {
  location <0, 1.5, -6.5>
  look_at  <0, 1.0, 0>
  angle 58
  right x*image_width/image_height
}

light_source { <-4, 7, -6> color rgb 1 }
light_source { < 5, 4, -5> color rgb 0.3 }

#declare Radius = 0.8;
#declare Spacing = 1.8;

// Clear glass: a white pigment that filters 95 % of the light through, a faint
// reflection and a tight highlight. Each copy below adds its own interior.
#declare Ball = sphere {
  <0, Radius, 0>, Radius
  pigment { color rgbf <0.98, 0.98, 0.98, 0.95> }
  finish { ambient 0 diffuse 0.05 reflection 0.08 phong 0.9 phong_size 120 }
}

plane {
  y, 0
  pigment { checker color rgb <0.95, 0.95, 0.9> color rgb <0.8, 0.25, 0.2> scale 0.5 }
  finish { ambient 0.2 diffuse 0.7 }
}

// A checker wall 2.5 units behind the balls.
plane {
  -z, -2.5
  pigment { checker color rgb <0.95, 0.95, 0.9> color rgb <0.2, 0.3, 0.7> scale 0.5 }
  finish { ambient 0.25 diffuse 0.7 }
}

object { Ball interior { ior 1.333 } translate x*(-1.5*Spacing) }
object { Ball interior { ior 1.5 }   translate x*(-0.5*Spacing) }
object { Ball interior { ior 2.5 }   translate x*( 0.5*Spacing) }
object { Ball interior { ior 4 }     translate x*( 1.5*Spacing) }

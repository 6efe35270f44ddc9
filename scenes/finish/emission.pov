// emission.pov -- surfaces that glow
//
// `emission` adds a colour that does not depend on any light at all: the
// surface seems to glow.  (POV-Ray 3.7's `emission` does not light up other
// objects -- only radiosity would do that.)  Unlike `ambient`, it is not
// scaled by the scene's ambient_light.  Left: a dark sphere with no
// emission.  Middle: emission 0.5.  Right: a full-strength emission with no
// diffuse at all, which looks perfectly flat, like a disc cut out of paper.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb <0.3, 0.9, 0.4> } finish { diffuse 0.6 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.3, 0.9, 0.4> } finish { emission 0.5 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb <0.3, 0.9, 0.4> } finish { emission 1 diffuse 0 ambient 0 } }

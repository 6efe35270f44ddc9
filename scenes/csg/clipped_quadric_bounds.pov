// clipped_quadric_bounds.pov -- a clipped infinite quadric ends at its bounding box
//
// When a quadric is clipped, POV-Ray bounds it by its own extent across its axis (a
// cylinder's radius) and by the clip's box along it. A height_field counts everything
// below its lowest point as inside, so an infinite y-cylinder clipped by one carries on
// downwards; but rays that miss the cylinder's box (radius wide, the field's height
// tall) never test it, so the column seen from above ends where its box ends. Left: a
// y-cylinder clipped by a function height field; right: a cone clipped by a box, then
// scaled and rotated (its box follows it).

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 6, -6> look_at <0, 0, 0> angle 40 right x*image_width/image_height }
light_source { <10, 50, 1> color rgb 0.4 }
light_source { <60, 50, -100> color rgb 1 }
background { rgb <0.3, 0.35, 0.45> }

#declare Field = height_field {
  function 48, 48 { 0.6 + 0.4 * sin(x * 9) * cos(y * 7) }
  translate <-0.5, 0, -0.5> scale <6, 2, 6>
}

quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -1
  clipped_by { object { Field } }
  pigment { gradient y color_map { [0 rgb <0.8, 0.4, 0.2>] [1 rgb <0.2, 0.6, 0.9>] } scale 0.5 }
  finish { phong 0.3 }
  translate -1.6 * x
}

// The double cone x² + z² = y², clipped by a box.
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0
  clipped_by { box { <-2, -1.2, -2>, <2, 1.5, 2> } }
  pigment { checker rgb <0.9, 0.9, 0.7>, rgb <0.3, 0.5, 0.2> scale 0.4 }
  scale <0.8, 1, 0.8> rotate 20 * z translate <1.8, 0.2, 0>
}

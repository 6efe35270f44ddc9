// hexagon_brick.pov -- two more tiling patterns: hexagon and brick
//
// `hexagon` takes three colours and tiles the x-z plane with hexagons, so it
// is meant for floors (viewed along y).  `brick` takes a mortar colour and a
// brick colour and lays staggered bricks in every plane; `brick_size` and
// `mortar` change the proportions.  The floor here is a three-colour hexagon
// tiling, with each colour arranged so that no two neighbours match, and the
// wall behind is brick.  Both patterns are sharp-edged: every point is
// exactly one colour.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3, -6.5> look_at <0, 0.6, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.3 }
plane { y, 0 pigment { hexagon color rgb 0.9 color rgb 0.6 color rgb 0.3 scale 0.5 } }
box { <-3, 0, 1>, <3, 2.5, 1.3> pigment { brick color rgb 0.85 color rgb <0.7, 0.25, 0.15> scale 0.15 } }

// inverse.pov -- turning a shape inside out
//
// Every closed shape has an inside and an outside, and CSG relies on that.
// `inverse` swaps them: the inverse of a sphere is all of space except the
// ball.  The surface stays where it is, but its normal now points inwards.
// Intersecting a box with an inverse sphere is the same as a difference: it
// removes a ball from the box.  Here the box loses a sphere from its centre
// that is larger than the box is deep, so round holes open in its front and
// back faces and you can look into the curved hollow.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -5> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-3, 6, -6> color rgb 1 }
light_source { <3, 4, -5> color rgb 0.4 }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
intersection {
  box { <-1.5, 0, -0.6>, <1.5, 2, 0.6> }
  sphere { <0, 1, 0>, 0.9 inverse }
  pigment { color rgb <0.9, 0.7, 0.3> }
  rotate y*-20
}

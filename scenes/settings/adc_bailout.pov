// adc_bailout.pov -- stopping rays that no longer matter
//
// Besides the depth limit, POV-Ray stops a ray when its *weight* -- how much
// it can still change the pixel -- falls below `adc_bailout` (adaptive depth
// control, default 1/255).  Each reflection multiplies the weight by the
// reflection amount.  With the large value used here, 0.2, the mirror balls
// (reflection 0.4) still reflect the floor, the sky and each other, but a
// reflection inside a reflection would have weight 0.4 x 0.4 = 0.16 and is
// cut off: in each ball's mirror image, the other ball shows only its own
// dull grey, without the floor and sky it reflects itself.  A small
// bailout is exact but slower.

#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.2 }

camera { location <0, 1.5, -5> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.5, 0.7, 1> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
sphere { <-1.05, 1, 0>, 1 pigment { color rgb 0.3 } finish { reflection 0.4 } }
sphere { <1.05, 1, 0>, 1 pigment { color rgb 0.3 } finish { reflection 0.4 } }

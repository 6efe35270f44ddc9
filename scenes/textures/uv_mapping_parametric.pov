// uv_mapping_parametric.pov -- surface coordinates on a parametric surface
//
// A parametric's uv_mapping coordinates are the function parameters (u, v) at the
// hit: the low corner of the last subdivided piece of the (u, v) rectangle, so they
// are as fine as the accuracy. A wavy, tilted sheet over u, v in [0, 2] x [0, 1.5]
// filling the frame carries a checker that reads the parameters straight off, and a
// gradient bump normal also in (u, v). (One surface only: POV-Ray is slow on these.)

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
parametric {
  function { u * 1.5 - 1.5 }
  function { v * 1.6 - 1.2 }
  function { 0.3 * sin(3 * u) * cos(2 * v) }
  <0, 0>, <2, 1.5>
  contained_by { box { <-1.6, -1.3, -0.4>, <1.6, 1.3, 0.4> } }
  max_gradient 2 accuracy 0.001
  uv_mapping
  texture {
    pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale 1/8 }
    normal { gradient x 0.3 scale 1/4 }
  }
  rotate <-20, 25, 0> scale 1.3
}

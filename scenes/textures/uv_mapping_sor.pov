// uv_mapping_sor.pov -- surface coordinates on a surface of revolution
//
// On a sor, u is the angle about y and v is (segment + height fraction within the
// segment) / number of segments. The closed base and cap discs get POV-Ray's odd
// values: v = r/R - 1 on the base (-1 at the axis to 0 at the rim) and 2 - r/R on the
// cap: the tilted vase shows its cap, the copy turned to face its base to the camera
// shows the base's rings. (Head-on, because seen obliquely the rim where curve and
// disc meet sparkles with solver noise in both renderers, at different pixels.)

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -6> look_at <0, 0, 0> angle 52 right x*image_width/image_height }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 2, -8> color rgb 0.35 shadowless }

plane { z, 4 pigment { rgb 0.3 } }
#declare Vase = sor { 7,
  <1.3, -1.5>, <1.2, -1.0>, <1.0, -0.4>, <0.6, 0.3>, <0.9, 1.0>, <0.7, 1.4>, <0.2, 2.0>
}
object { Vase
  uv_mapping
  pigment { checker rgb <0.9, 0.8, 0.3>, rgb <0.1, 0.3, 0.6> scale <1/16, 1/10, 1> }
  rotate <-35, 20, 0> translate <-1.3, -0.1, 0>
}
object { Vase
  uv_mapping
  pigment { checker rgb 1, rgb <0.7, 0.1, 0.1> scale <1/12, 1/8, 1> }
  rotate <90, 0, 0> scale 0.9 translate <1.6, 0.2, -0.5>
}

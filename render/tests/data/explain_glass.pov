// A teaching scene for `povrs explain`: a glass prism and a glass ball over a
// checkered floor. Camera rays through the ball show a reflected ray plus a refracted
// ray entering (ior 1 -> 1.5) and leaving it; rays that enter the prism's long face
// meet its short faces at about 45 degrees, beyond the critical angle (41.8 degrees for
// ior 1.5), and are totally internally reflected (try --pixel 17,27 at +W80 +H60).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.6> }
plane { y, -1 pigment { checker rgb 0.9, rgb <0.2, 0.1, 0.1> } }
#declare Glass = material {
  texture { pigment { rgbf <0.95, 1, 0.95, 0.95> } finish { reflection 0.1 specular 0.6 } }
  interior { ior 1.5 }
}
sphere { <1.3, 0.2, 0>, 1 material { Glass } }
// A right-angled prism: a box cut along its diagonal, turned so that its long face
// looks at the camera.
intersection {
  box { -1, 1 }
  plane { <1, 0, -1>, 0 }
  material { Glass }
  rotate y * 45
  translate <-1.5, 0, 1>
}

// legacy_no_version.pov -- scenes without a #version line
//
// A scene that does not start with `#version 3.7;` is read as an old (3.6 or
// earlier) scene.  POV-Ray then keeps the old behaviour: no gamma handling
// unless asked for (colours go to the image unchanged) and some older
// defaults.  That is why this scene, which has no version line and no
// assumed_gamma, looks darker and more contrasty than the same colours in
// a 3.7 scene.  Always start new scenes with a #version line.

camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <5, 8, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }

plane { y, 0 pigment { checker color rgb 1 color rgb <0.3, 0.3, 0.3> } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgb <1, 0.5, 0.5> } finish { phong 1 } }
sphere { <1.2, 1, 0>, 1 pigment { color rgb <0.5, 1, 0.5> } finish { ambient 0.3 diffuse 0.8 brilliance 3 } }

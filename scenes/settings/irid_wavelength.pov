// irid_wavelength.pov -- the wavelengths used for iridescence
//
// The thin-film colours of `irid` depend on how the film thickness compares
// with the wavelengths of red, green and blue light.  `irid_wavelength` in
// global_settings sets those three wavelengths (relative numbers, default
// <0.25, 0.18, 0.14>).  This scene uses the same three irid spheres as
// finish/iridescence.pov but with much longer wavelengths,
// <0.7, 0.5, 0.4>, so the colour shifts are slower and the tints across
// each sphere change.

#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength <0.7, 0.5, 0.4> }

camera { location <0, 2.5, -7> look_at <0, 0.9, 0> right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <-2.3, 1, 0>, 1 pigment { color rgb 0.9 } finish { irid { 0.3 thickness 0.4 } phong 0.5 } }
sphere { <0, 1, 0>, 1 pigment { color rgb 0.9 } finish { irid { 0.6 thickness 0.4 } phong 0.5 } }
sphere { <2.3, 1, 0>, 1 pigment { color rgb 0.9 } finish { irid { 0.9 thickness 0.4 } phong 0.5 } }

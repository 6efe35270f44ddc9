// text_fonts.pov -- where text finds its font
//
// POV-Ray has four fonts built in: `internal 0` (its logo font, also used
// for any unknown number), 1 (timrom, serif), 2 (cyrvetic, sans serif) and
// 3 (crystal, monospace).  Top row: internal 1 and internal 3.  Bottom row:
// `ttf "cyrvetic"` written without its extension -- POV-Ray tries the name
// as given, then with ".ttf" and ".TTF" appended, in the scene's folder and
// every library path -- and `internal 7`, which falls back to font 0.

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <2, 0.5, -4> look_at <2, 0.5, 0> }
light_source { <0, 5, -5> rgb 1 }
plane { z, 0.3 pigment { rgb 0.2 } }

text { internal 1 "Ab1" 0.2, 0 pigment { rgb <1, 0.5, 0> } translate <-0.2, 0.6, 0> }
text { internal 3 "Xy" 0.2, 0 pigment { rgb <0, 0.5, 1> } translate <2.2, 0.6, 0> }
text { ttf "cyrvetic" "Qz" 0.2, 0 pigment { rgb 1 } translate <0, -0.5, 0> }
text { internal 7 "P" 0.2, 0 pigment { rgb <0.6, 1, 0.4> } translate <3, -0.5, 0> }

// coincident_boxes.pov -- boxes whose faces coincide, as in a chessboard
//
// Dark squares sink into a light base so that their top faces lie exactly in the
// base's top face (as in POV-Ray's advanced/pawns.pov). POV-Ray moves the corners of a
// box that is only translated and scaled instead of keeping a transform, so both faces
// are at exactly the same distance along every ray and the first object found keeps
// the hit: the squares show clean, without speckles of the base between them.

#version 3.7;
global_settings { assumed_gamma 1 }

camera { location <-6, 5, -10> look_at <0, 0, 0> angle 45 right x*image_width/image_height }
light_source { <10, 30, -20> color rgb 1 }

#declare Unit = box { -1, 1 }
#declare Square = object { Unit pigment { rgb <0.35, 0.12, 0.08> } finish { phong 0.3 } }
union {
  #for (I, -2, 1)
    #for (J, -2, 1)
      #if (mod(I + J + 4, 2) = 0)
        object { Square scale <0.5, 1, 0.5> translate <I + 0.5, -1, J + 0.5> }
      #end
    #end
  #end
  object { Unit scale <2, 0.25, 2> translate -0.25 * y pigment { rgb <0.8, 0.7, 0.4> } }
  scale 1.5
}

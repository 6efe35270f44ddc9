// coincident.pov -- which of two coincident surfaces is seen
//
// When two objects share a surface exactly (same sphere written twice, a box
// repeated with another texture), the ray meets both at the same depth.
// POV-Ray shows the one declared first, whatever order its bounding tree
// tests them in.  Every pair here is written gold first, blue second, so the
// whole picture must be gold: a blue spot means the later object won a tie.
// The grid is large enough that the bounding tree mixes the pairs' order.
// (POV-Ray's own choice comes from its bounding queue and can flip on a rare
// ray; from this camera it never does.)

#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 9.4, -12> look_at <0, 0, 0> right x*image_width/image_height angle 40 }
light_source { <-10, 20, -15> color rgb 1 }

#declare Gold = texture { pigment { color rgb <1, 0.75, 0.2> } finish { specular 0.4 } }
#declare Blue = texture { pigment { color rgb <0.1, 0.1, 1> } }

plane { y, -0.5 texture { Gold } }
plane { y, -0.5 texture { Blue } }

union {
  #declare X = -6;
  #while (X <= 6)
    #declare Z = -4;
    #while (Z <= 4)
      #if (mod(X + Z + 10, 2) = 0)
        sphere { <X, 0, Z>, 0.4 texture { Gold } }
        sphere { <X, 0, Z>, 0.4 texture { Blue } }
      #else
        box { <X - 0.3, -0.3, Z - 0.3>, <X + 0.3, 0.3, Z + 0.3> texture { Gold } }
        box { <X - 0.3, -0.3, Z - 0.3>, <X + 0.3, 0.3, Z + 0.3> texture { Blue } }
      #end
      #declare Z = Z + 1;
    #end
    #declare X = X + 1;
  #end
}

// One render of POV-Ray 3.7's normal-only perturbations on the plane y = 0, seen from
// straight above with an orthographic camera: a white, purely diffuse surface lit by one
// parallel light, so each linear pixel is max(0, N·L) for the perturbed normal N.
// Declare Pattern (1..7) and Light (1..3) on the command line.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> direction <0, -1, 0> up <0, 0, 6> right <6, 0, 0> }
#declare L = array[3] { <1, 3, 0>, <0, 1, 0>, <0, 3, -1> };
light_source { L[Light - 1] * 1000 color rgb 1 parallel point_at 0 }
plane { y, 0
  pigment { rgb 1 }
  finish { ambient 0 diffuse 1 }
  #switch (Pattern)
    #case (1) normal { bumps 0.6 } #break
    #case (2) normal { dents 1.5 } #break
    #case (3) normal { wrinkles 0.4 } #break
    #case (4) normal { ripples 0.5 frequency 2 } #break
    #case (5) normal { waves 0.7 frequency 3 phase 0.1 } #break
    #case (6) normal { quilted 0.8 control0 0.3 control1 0.9 } #break
    #case (7) normal { facets coords 0.5 size 0.3 } #break
  #end
}

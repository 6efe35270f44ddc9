// Prints reference values of POV-Ray 3.7's noise-based patterns through pattern functions
// (Warp_EPoint + Evaluate_TPat) for render/tests/noise_patterns_reference.rs.
#version 3.7;
#declare R = seed(7031);
#macro Coord(Span)
  (int((rand(R) * 2 - 1) * Span * 256) / 256)
#end
#macro Emit(Name, G, F)
  #local I = 0;
  #while (I < 150)
    #local S = select(mod(I, 3) - 1.5, 2, 20, 300);
    #local P = <Coord(S), Coord(S), Coord(S)>;
    #debug concat(Name, " ", str(G,0,0), " ", vstr(3, P, " ", 0, 8), " ", str(F(P.x, P.y, P.z),0,10), "\n")
    #local I = I + 1;
  #end
#end
#declare G = 1;
#while (G <= 3)
  Emit("bozo", G, function { pattern { bozo noise_generator G } })
  Emit("dents", G, function { pattern { dents noise_generator G } })
  Emit("granite", G, function { pattern { granite noise_generator G } })
  Emit("wrinkles", G, function { pattern { wrinkles noise_generator G } })
  Emit("agate", G, function { pattern { agate noise_generator G } })
  Emit("agate_t", G, function { pattern { agate agate_turb 0.7 turbulence 0.4 octaves 4 omega 0.6 lambda 2.5 noise_generator G } })
  Emit("marble", G, function { pattern { marble noise_generator G } })
  Emit("marble_t", G, function { pattern { marble turbulence 0.8 noise_generator G } })
  Emit("wood_t", G, function { pattern { wood turbulence <0.1, 0.05, 0> octaves 3 noise_generator G } })
  Emit("spiral1_t", G, function { pattern { spiral1 5 turbulence 0.3 noise_generator G } })
  Emit("spiral2", G, function { pattern { spiral2 3 noise_generator G } })
  Emit("bozo_t", G, function { pattern { bozo turbulence <0.6, 0.3, 0.9> octaves 4 omega 0.6 lambda 2.5 noise_generator G } })
  Emit("bozo_w", G, function { pattern { bozo warp { turbulence 0.5 octaves 2 } scale 2 warp { turbulence <0, 1, 0> lambda 3 } noise_generator G } })
  Emit("crackle_s", G, function { pattern { crackle solid noise_generator G } })
  #declare G = G + 1;
#end
Emit("cells", 0, function { pattern { cells } })
Emit("crackle", 0, function { pattern { crackle } })
Emit("crackle_f", 0, function { pattern { crackle form <0.3, -0.5, 0.9> offset 0.2 } })
Emit("crackle_m1", 0, function { pattern { crackle metric 1 form <-0.5, 1, 0> } })
Emit("crackle_m3", 0, function { pattern { crackle metric 3 offset 0.1 } })
Emit("w_repeat", 0, function { pattern { bozo warp { repeat x*0.7 offset <0.1, 0.2, 0.3> flip <1, 0, 1> } } })
Emit("w_bh", 0, function { pattern { bozo warp { black_hole <0.5, 0, 0.2>, 1.3 strength 1.5 falloff 1.7 } } })
Emit("w_bh_rep", 0, function { pattern { bozo warp { black_hole <0, 0, 0>, 0.4 repeat <1, 1, 1> inverse } } })
Emit("w_bh_unc", 0, function { pattern { bozo warp { black_hole <0, 0, 0>, 0.4 repeat <1, 0, 1> turbulence <0.2, 0, 0.3> } } })
Emit("w_cyl", 0, function { pattern { bozo warp { cylindrical } } })
Emit("w_cyl_o", 0, function { pattern { bozo warp { cylindrical orientation y dist_exp 1 } } })
Emit("w_sph", 0, function { pattern { bozo warp { spherical dist_exp 0.5 } } })
Emit("w_tor", 0, function { pattern { bozo warp { toroidal major_radius 1.5 orientation x } } })
Emit("w_planar", 0, function { pattern { bozo warp { planar x, 0.3 } } })
Emit("w_cubic", 0, function { pattern { bozo warp { cubic } } })
Emit("ripples", 0, function { pattern { ripples } })
Emit("waves", 0, function { pattern { waves } })
Emit("ripples_f", 0, function { pattern { ripples frequency 3 phase 0.2 } })
Emit("waves_f", 0, function { pattern { waves frequency 0.5 phase 0.4 } })

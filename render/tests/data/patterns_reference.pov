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
Emit("ripples", 0, function { pattern { ripples } })
Emit("waves", 0, function { pattern { waves } })
Emit("ripples_f", 0, function { pattern { ripples frequency 3 phase 0.2 } })
Emit("waves_f", 0, function { pattern { waves frequency 0.5 phase 0.4 } })

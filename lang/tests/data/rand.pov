// The first 1000 values of rand(seed(N)) for several seeds: a "seed N" line, then one
// value a line. tests/rand.rs compares povrs's output with POV-Ray's (rand_povray.txt).
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Seeds = array[5] {0, 42, 12345, -7, 2147483647};
#for (K, 0, 4)
  #debug concat("seed ", str(Seeds[K], 0, 0), "\n")
  #declare S = seed(Seeds[K]);
  #for (I, 0, 999)
    #debug concat(str(rand(S), 0, 12), "\n")
  #end
#end

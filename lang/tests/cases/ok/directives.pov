#version 3.7;
#declare N = 3;
#if (N > 2)
  #debug "if-true\n"
#elseif (N > 1)
  #debug "elseif\n"
#else
  #debug "else\n"
#end
#switch (N)
  #case (2) #debug "case 2\n"
  #case (3) #debug "case 3\n"
  #case (4) #debug "case 4 (fall-through)\n" #break
  #else #debug "not reached\n"
#end
#declare I = 0;
#while (I < N)
  #debug concat("while ", str(I, 0, 0), "\n")
  #declare I = I + 1;
#end
#for (J, 0, 1, 0.5) #debug concat("for ", str(J, 0, 1), "\n") #end
// Directives in the middle of a statement leave only their tokens.
box { #if (N = 3) <1,2,3> #else <4,5,6> #end, 1 }

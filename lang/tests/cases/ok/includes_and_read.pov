// Library paths are searched in order; ".inc" is appended when the name alone is missing.
#include "which.inc"
#include "only2"
#debug concat(Which, " ", Only2, "\n")
#ifndef (OnlyInc2) #debug "inc2/which.inc was not read\n" #end
// #read takes strings, floats and vectors separated by commas.
#fopen F "data.txt" read
#read (F, S, N, V, M)
#debug concat(S, "|", str(N, 0, 1), "|", vstr(3, V, ",", 0, 1), "|", str(M, 0, 1), "\n")
#fclose F

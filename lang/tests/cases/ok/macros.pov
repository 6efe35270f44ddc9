#macro Sq(X) (X * X) #end
#macro Fact(N)
  #if (N <= 1) #local R = 1; #else #local R = N * Fact(N - 1); #end
  R
#end
#macro Bump(V) #declare V = V + 1; #end
#declare Q = 10;
Bump(Q) Bump(Q)
#debug concat(str(Sq(3) + 1, 0, 0), " ", str(Fact(6), 0, 0), " ", str(Q, 0, 0), "\n")
// A macro may produce scene tokens.
#macro Ball(R) sphere { 0, R } #end
Ball(2)

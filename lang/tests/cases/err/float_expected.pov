#declare V = <1, 2, 3>;
#declare F = sqrt(V);

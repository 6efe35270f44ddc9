#declare V = <1, 2>;
#declare Z = V.z;

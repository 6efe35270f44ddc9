#version 3.7;
#declare V = <1, 2> + <1, 2, 3>;
#debug concat(vstr(3, V, ",", 0, 1), "\n")
#debug concat(str(3 * -2, 0, 1), " ", str(2 - -3, 0, 1), " ", str(2 + (1 < 2) * 3, 0, 1), "\n")
#debug concat(str(-<1, 2, 3>.y, 0, 1), " ", str((0 ? 5 : 7), 0, 1), "\n")
#declare C = rgb 1 transmit 0.5;
#debug concat(vstr(5, C, ",", 0, 2), " gray=", str(C.gray, 0, 3), "\n")
#declare R = seed(1);
#debug concat(str(rand(R), 0, 10), " ", str(rand(R), 0, 10), "\n")
#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} };
#declare A[1][2] = 60;
#debug concat(str(A[1][2] + A[0][0], 0, 0), " dims=", str(dimensions(A), 0, 0), "\n")
#debug concat(substr("povray", 2, 3), strupr("x"), chr(65), str(1.5, 5, 2), str(2, -5, 1), "\n")
#debug concat(str(vlength(vcross(x, y)), 0, 1), " ", vstr(3, vrotate(x, <0, 0, 90>), ",", 0, 3), "\n")

// Splines and user functions evaluated at parse time (values checked against POV-Ray 3.7).
#declare C = spline { cubic_spline 0, <0,0>, 1, <1,3>, 2, <2,1>, 4, <4,5>, 5, <5,0> }
#declare N = spline { natural_spline 0, <0,0>, 1, <1,3>, 2, <2,1>, 4, <4,5>, 5, <5,0> }
#debug concat(str(C(1.75).y, 0, 6), " ", str(N(3.25).y, 0, 6), " ", str(C(2.5, natural_spline).y, 0, 6), "\n")
#declare F = function(a, b) { a * 2 + select(b - 1, 10, 20) }
#declare G = function { F(x, y) + max(z, 1) + select(x, 1, 2) }
#debug concat(str(F(1, 0), 0, 1), " ", str(G(1, 5, 0), 0, 1), "\n")

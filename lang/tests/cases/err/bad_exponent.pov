#declare Big = 1e+;

#declare A = 1;
#frobnicate A

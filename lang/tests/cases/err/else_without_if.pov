#declare A = 1;
#else
#declare A = 2;

#declare N = 5;
#debug N

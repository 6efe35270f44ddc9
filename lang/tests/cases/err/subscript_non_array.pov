#declare Plain = 1;
#declare Plain[0] = 2;

#declare X = (1 + 2 * (3 - 4);
#declare Y = X;

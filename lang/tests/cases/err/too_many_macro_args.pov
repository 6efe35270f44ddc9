#macro Twice(X) (2 * X) #end
#declare T = Twice(1, 2, 3);

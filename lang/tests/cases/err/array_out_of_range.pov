#declare Values = array[3] {1, 2, 3};
#declare I = 3;
#declare V = Values[I];

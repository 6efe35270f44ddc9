#declare Values = array[4];
#declare Values[0] = 1;
#declare V = Values[2] + 1;

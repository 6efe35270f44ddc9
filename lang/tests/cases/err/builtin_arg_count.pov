#declare S = str(1.5);

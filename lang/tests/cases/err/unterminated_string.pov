#declare Name = "never closed;
#declare B = 2;

#macro Half(X)
  (X / 2)
#declare H = Half(4);

sphere { 0, 1 pigment { rgb 1 } <1,2,3> }

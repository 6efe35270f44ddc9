plane { y, 0 pigment { checker color_map { [0 rgb 0] [1 rgb 1] } } }

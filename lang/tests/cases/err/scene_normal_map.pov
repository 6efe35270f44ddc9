sphere { 0, 1 normal { bumps color_map { [0 rgb 0] } } }

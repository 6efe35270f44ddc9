plane { 0, 1 }

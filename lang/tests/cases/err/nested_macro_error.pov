#include "shapes_lib.inc"
#declare R = Outer(2);

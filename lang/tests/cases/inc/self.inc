// Included by err/include_recursion.pov: includes itself until the nesting limit.
#include "self.inc"

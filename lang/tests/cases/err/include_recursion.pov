#include "self.inc"

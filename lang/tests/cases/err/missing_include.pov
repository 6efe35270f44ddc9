#include "chain.inc"
Load("does_not_exist.inc")

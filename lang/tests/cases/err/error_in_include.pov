#version 3.7;
#include "broken.inc"

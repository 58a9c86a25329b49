// Parses one include that tests/run.sh wrote from a hostile input name
// (tests/inject/names); renders one black pixel.
#version 3.7;
#include "hostile.inc"

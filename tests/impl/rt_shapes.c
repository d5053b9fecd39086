/* rt_shapes.h's implementation, compiled once per test configuration (see the Makefile) */
#include "rt.h"
#define RT_SHAPES_IMPLEMENTATION
#include "rt_shapes.h"

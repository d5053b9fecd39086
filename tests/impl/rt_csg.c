/* rt_csg.h's implementation, compiled once per test configuration (see the Makefile) */
#include "rt.h"
#include "rt_shapes.h"
#define RT_CSG_IMPLEMENTATION
#include "rt_csg.h"

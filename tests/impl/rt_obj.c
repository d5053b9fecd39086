/* rt_obj.h's implementation, compiled once per test configuration (see the Makefile) */
#define RT_OBJ_IMPLEMENTATION
#include "rt_obj.h"

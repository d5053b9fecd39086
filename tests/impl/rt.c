/* rt.h's implementation, compiled once per test configuration (see the Makefile) */
#define RT_IMPLEMENTATION
#include "rt.h"

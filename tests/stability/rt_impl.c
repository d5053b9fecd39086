/* rt_impl.c - rt.h's implementation, in a translation unit of its own: it is compiled with
   exactly the flags of the build under test, the suite's own code (stab.c) with the same
   flags plus -fno-tree-slp-vectorize where the compiler is GCC (see build.sh). */
#define RT_IMPLEMENTATION
#include "rt.h"

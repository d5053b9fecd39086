/* rt_impl.c - rt.h's implementation, and that of the shapes and CSG built on its
   user-geometry seam (examples/rt_shapes.h, rt_csg.h: the I and J cases), in a translation
   unit of their own: compiled with exactly the flags of the build under test, the suite's
   own code (stab.c) with the same flags plus -fno-tree-slp-vectorize where the compiler is
   GCC (see build.sh). */
#define RT_IMPLEMENTATION
#include "rt.h"
#define RT_SHAPES_IMPLEMENTATION
#include "rt_shapes.h"
#define RT_CSG_IMPLEMENTATION
#include "rt_csg.h"

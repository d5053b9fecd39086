/* rt_image.h's implementation, compiled once per test configuration (see the Makefile) */
#define RT_IMAGE_IMPLEMENTATION
#include "rt_image.h"

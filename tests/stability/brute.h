/* brute.h - rt.h built a second time, without its BVH (RT_NO_BVH), in brute.c: the
   brute-force reference of A4 and A5. Every bounded primitive is tested for every ray by
   the very same intersection routines, so a BVH that loses nothing gives identical hits. */
#ifndef STAB_BRUTE_H
#define STAB_BRUTE_H
#include "rt.h"

typedef struct brute brute;
brute *brute_create(void);
int brute_add_triangle(brute *b, rt_vec3 p0, rt_vec3 p1, rt_vec3 p2);
int brute_commit(brute *b);             /* 1 on success; checks that no BVH was built */
int brute_intersect(brute *b, const rt_ray *ray, rt_hit *hit);
void brute_destroy(brute *b);
#endif

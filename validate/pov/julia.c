/* julia.c - julia_fractal { <c> [quaternion | hypercomplex] [sqr | cube | reciprocal]
   max_iteration n precision p slice <s>, d } read as POV-Ray 3.7 reads it, an N_JULIA node
   that shapes.c builds as examples/rt_shapes.h's rt_julia. Defaults as POV-Ray's:
   quaternion sqr, 20 iterations, precision 20 (a least step of 1 / 20), slice <0,0,0,1>, 0.
   The slice vector is made unit length; precision below 1 is 1, max_iteration below 1 is 1.
   The hypercomplex functions exp, ln, sin ... and pwr are refused where named. */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <math.h>
#include <string.h>

/* a 4-D vector: a float is all four components, a 3-D vector's fourth is 0 */
static void pv_julia_vector4(pv_parser *P, double v[4])
{
    pv_val r;
    pv_pos pos;
    int k;
    pv_next(P);
    pos = P->tok.pos;
    pv_unget(P);
    pv_relfactor(P, &r);
    if (r.n > 4) pv_fail(P, &pos, "expected a 4-D vector, found a colour");
    for (k = 0; k < 4; k++) v[k] = r.n == 1 ? r.v[0] : k < r.n ? r.v[k] : 0;
}

pv_node *pv_julia_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    pv_node *n = pv_node_new(P, N_JULIA, &pos);
    rt_julia *j = (rt_julia *)pv_keep(P, sizeof *j);
    int func = RT_JULIA_SQR;
    pv_pos func_pos = pos;
    memset(j, 0, sizeof *j);
    j->algebra = RT_JULIA_QUATERNION;
    j->iterations = 20;
    j->step = 1.0 / 20.0;
    j->slice[3] = 1;
    pv_expect(P, '{');
    pv_enter(P);
    pv_julia_vector4(P, j->c);
    for (;;) {
        pv_pos at;
        pv_next(P);
        at = P->tok.pos;
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW) {
            switch (P->tok.kw) {
            case K_max_iteration: {
                double v = floor(pv_float(P));
                j->iterations = v < 1 ? 1 : v > RT_JULIA_MAX_ITERATIONS ? RT_JULIA_MAX_ITERATIONS + 1 : (int)v;
                if (j->iterations > RT_JULIA_MAX_ITERATIONS)
                    pv_fail(P, &at, "max_iteration above %d is not supported by rt", RT_JULIA_MAX_ITERATIONS);
                continue;
            }
            case K_precision: {
                double v = pv_float(P);
                if (!(v >= 1)) v = 1;      /* NaN too */
                j->step = 1.0 / v;
                continue;
            }
            case K_slice: {
                double l;
                int k;
                pv_julia_vector4(P, j->slice);
                pv_comma(P);
                j->slice_dist = pv_float(P);
                l = j->slice[0] * j->slice[0] + j->slice[1] * j->slice[1] + j->slice[2] * j->slice[2] + j->slice[3] * j->slice[3];
                if (!(fabs(l) >= 1e-10)) pv_fail(P, &at, "the slice vector is zero (POV-Ray stops here too)");
                if (!(fabs(j->slice[3]) >= 1e-10)) pv_fail(P, &at, "the slice's t component is zero (POV-Ray stops here too)");
                l = sqrt(l);
                for (k = 0; k < 4; k++) j->slice[k] /= l;
                continue;
            }
            case K_quaternion: j->algebra = RT_JULIA_QUATERNION; continue;
            case K_hypercomplex: j->algebra = RT_JULIA_HYPERCOMPLEX; continue;
            case K_sqr: func = RT_JULIA_SQR; func_pos = at; continue;
            case K_cube: func = RT_JULIA_CUBE; func_pos = at; continue;
            case K_reciprocal: func = RT_JULIA_RECIPROCAL; func_pos = at; continue;
            case K_exp: case K_ln: case K_sin: case K_asin: case K_cos: case K_acos: case K_tan: case K_atan:
            case K_sinh: case K_asinh: case K_cosh: case K_acosh: case K_tanh: case K_atanh:
                pv_fail(P, &at, "a julia_fractal's '%s' function is not supported by rt (sqr, cube, reciprocal only)", pv_kw_name(P->tok.kw));
            }
        }
        if (!pv_object_mod(P, n)) pv_expected(P, "a julia_fractal item, an object modifier or '}' in the julia_fractal");
    }
    if (j->algebra == RT_JULIA_QUATERNION && func == RT_JULIA_RECIPROCAL)
        pv_fail(P, &func_pos, "a quaternion julia_fractal has sqr and cube only (POV-Ray stops here too)");
    j->func = func;
    n->julia = j;
    pv_leave(P);
    return n;
}

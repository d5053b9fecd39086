/* poly.c - POV-Ray's polynomial surfaces: poly { order, <coefficients> }, cubic { <20> } and
   quartic { <35> }, as examples/rt_shapes.h's rt_shape_poly (built by shapes.c).

   The coefficients run over the monomials x^i y^j z^k, i + j + k <= order, in POV-Ray's
   order (i, then j, then k descending); the surface is where the polynomial is 0, its inside
   where it is negative. Orders 2 to 35, as POV-Ray's. `sturm` (an object modifier, here
   or in an object { } of the shape) has no effect: rt's root finder isolates every real
   root anyway. */
#include "pv.h"

#include "examples/rt_shapes.h"

#include <stdio.h>

pv_node *pv_poly_parse(pv_parser *P)
{
    pv_pos pos = P->tok.pos;
    int kw = P->tok.kw, order, ncoef, i;
    const char *name = kw == K_cubic ? "cubic" : kw == K_quartic ? "quartic" : "poly";
    char what[64];
    pv_node *n = pv_node_new(P, N_POLY, &pos);
    pv_expect(P, '{');
    pv_enter(P);
    if (kw == K_poly) {
        pv_pos opos;
        double o;
        pv_next(P);
        opos = P->tok.pos;
        pv_unget(P);
        o = pv_float(P);
        if (!(o >= 2 && o <= RT_SHAPE_POLY_MAX_ORDER) || o != (int)o)
            pv_fail(P, &opos, "a poly's order must be a whole number from 2 to %d, found %g", RT_SHAPE_POLY_MAX_ORDER, o);
        order = (int)o;
        pv_comma(P);
    } else {
        order = kw == K_cubic ? 3 : 4;
    }
    ncoef = rt_shape_poly_coefs(order);
    n->g[0] = order;
    n->coef = (rt_real *)pv_keep(P, (size_t)ncoef * sizeof(rt_real));
    pv_expect(P, '<');
    for (i = 0; i < ncoef; i++) {
        if (i) {
            pv_next(P);
            if (P->tok.type == '>')
                pv_fail(P, &P->tok.pos, "this %s of order %d needs %d coefficients, found %d", name, order, ncoef, i);
            pv_unget(P);
            pv_comma(P);
        }
        n->coef[i] = (rt_real)pv_float(P);
    }
    pv_next(P);
    if (P->tok.type != '>') {
        if (P->tok.type == ',') pv_fail(P, &P->tok.pos, "this %s of order %d takes %d coefficients, found more", name, order, ncoef);
        pv_expected(P, "'>'");
    }
    snprintf(what, sizeof what, "an object modifier or '}' in the %s", name);
    pv_object_mods(P, n, what);
    pv_leave(P);
    return n;
}

/* function.h - POV-Ray's user functions (function.c): `function { expression }`,
   `function(a, b, ...) { ... }`, `function { pigment { ... } }`, `function { pattern { ... } }`
   and functions.inc's `internal(N)` functions, compiled once into a small stack program that
   render threads evaluate concurrently (no state is written while evaluating). */
#ifndef PV_FUNCTION_H
#define PV_FUNCTION_H

#include "pv.h"

#define PV_FN_MAX_PARAMS 16
#define PV_FN_MAX_STACK 64         /* the operand stack a function's program may use */

typedef struct pv_fn pv_fn;

/* P->tok is 'function': reads it (kept as long as the scene, pv_keep). */
pv_fn *pv_function_parse(pv_parser *P);
int pv_fn_nparams(const pv_fn *f);
/* 1: a float function; 5: a colour (a pigment function) */
int pv_fn_ncomps(const pv_fn *f);
/* The value (a colour function: its first component) at args (pv_fn_nparams of them) */
double pv_fn_eval(const pv_fn *f, const double *args);
/* All components into out (pv_fn_ncomps of them) */
void pv_fn_eval_all(const pv_fn *f, const double *args, double out[5]);
/* A call F(args) in an expression, P->tok being F's identifier (an S_FUNCTION) */
void pv_fn_call_expr(pv_parser *P, const pv_fn *f, pv_val *r);
/* Whether '(' follows (a call), P->tok being a function's identifier */
int pv_fn_call_follows(pv_parser *P);
/* The value at p for the function pattern of a pigment (a pattern's callback) */
double pv_fn_pattern(const void *fn, double x, double y, double z);

/* isosurface.c: isosurface { } (N_ISOSURFACE), at the keyword */
pv_node *pv_isosurface_parse(pv_parser *P);
void pv_isosurface_desc(pv_parser *P, const pv_node *n, pv_mat m, int inverse, rt_user_desc *d);
void pv_isosurface_emit(pv_parser *P, rt_scene *scene, const pv_node *n, pv_mat m, int mat, unsigned flags);

#endif

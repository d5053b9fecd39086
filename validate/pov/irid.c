/* irid.c - finish { irid { amount thickness T turbulence U } } and global_settings
   { irid_wavelength } as POV-Ray 3.7 renders them (rt.h's rt_finish.irid does the shading).

   The film's thickness at a world point (not the texture's or the object's space: POV-Ray
   varies it by the intersection point) is T (1 + U (2 turb(p) - 1)), turb the scene noise
   generator's scalar turbulence with 5 octaves, omega 0.5 and lambda 2. The default
   wavelengths are 0.70, 0.52, 0.48 (rt_material_default()). */
#include "pv.h"
#include "noise.h"
#include "pattern.h"

typedef struct pv_irid_film {
    double turb;
    int generator;
    const pov_noise *noise;
    pov_turbulence t;
    struct pv_irid_film *next;
} pv_irid_film;

static double pv_irid_film_at(rt_vec3 p, void *user)
{
    const pv_irid_film *F = (const pv_irid_film *)user;
    pov_vec3 u;
    u.x = p.x; u.y = p.y; u.z = p.z;
    return 1 + F->turb * (2 * pov_turbulence_value(F->noise, u, &F->t, F->generator) - 1);
}

void pv_parse_irid(pv_parser *P, pv_finish *F)
{
    pv_expect(P, '{');
    pv_enter(P);
    F->f.irid = (float)pv_float(P);
    for (;;) {
        pv_next(P);
        if (P->tok.type == '}') break;
        if (P->tok.type == TK_KW && P->tok.kw == K_thickness) F->f.irid_thickness = (float)pv_float(P);
        else if (P->tok.type == TK_KW && P->tok.kw == K_turbulence) F->irid_turb = pv_float(P);
        else pv_expected(P, "thickness, turbulence or '}' in irid");
    }
    pv_leave(P);
}

void pv_parse_irid_wavelength(pv_parser *P)
{
    double c[5];
    pv_colour(P, c, 0);
    P->irid_wavelength[0] = c[0];
    P->irid_wavelength[1] = c[1];
    P->irid_wavelength[2] = c[2];
    P->irid_wl_set = 1;
}

void pv_irid_build(pv_parser *P, const pv_finish *F, rt_finish *f)
{
    pv_irid_film *film;
    int gen = pv_scene_noise_generator(P);
    if (P->irid_wl_set)
        f->irid_wavelength = rt_rgb((float)P->irid_wavelength[0], (float)P->irid_wavelength[1], (float)P->irid_wavelength[2]);
    if (F->irid_turb == 0) return;
    for (film = P->irid_films; film; film = film->next)   /* one program per turbulence: materials stay shared */
        if (film->turb == F->irid_turb && film->generator == gen) break;
    if (!film) {
        film = (pv_irid_film *)pv_keep(P, sizeof *film);
        film->turb = F->irid_turb;
        film->generator = gen;
        film->noise = &pv_pattern_tables(P)->noise;
        film->t = pov_turbulence_default();
        film->t.octaves = 5;
        film->next = P->irid_films;
        P->irid_films = film;
    }
    f->irid_film = pv_irid_film_at;
    f->irid_user = film;
}

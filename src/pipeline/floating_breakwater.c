/* floating_breakwater.c: the case's moored floating section as the wave field's breakwater
 * (floating_breakwater.h), moved here from cmd_wavefield.c. */
#include "floating_breakwater.h"

#include <string.h>

/* The moored floating section's R(omega) and T(omega), including its radiated waves: one
 * hydrodynamic + motion solve per frequency serves both (the wave field asks for R and T of the
 * same omega in turn). */
static int floating_point(lw_floating_breakwater *f, double omega, lw_error *err)
{
    if (f->omega == omega && omega > 0)
        return LW_OK;
    f->omega = 0;
    LW_TRY(lw_motion_run_solve_at(&f->run, omega, &f->point, err));
    f->omega = omega;
    return LW_OK;
}

static int floating_transmission(void *ctx, double omega, double complex *t, lw_error *err)
{
    LW_TRY(floating_point(ctx, omega, err));
    *t = ((lw_floating_breakwater *)ctx)->point.transmission;
    return LW_OK;
}

static int floating_reflection(void *ctx, double omega, double complex *r, lw_error *err)
{
    LW_TRY(floating_point(ctx, omega, err));
    *r = ((lw_floating_breakwater *)ctx)->point.reflection;
    return LW_OK;
}

int lw_floating_breakwater_attach(const lw_case *c, lw_floating_breakwater *fb,
                                  lw_wavefield_params *p, lw_error *err)
{
    memset(fb, 0, sizeof *fb);
    LW_TRY(lw_motion_run_compute(c, 0, &fb->run, err));
    p->breakwater.floating_transmission = floating_transmission;
    p->breakwater.floating_reflection = floating_reflection;
    p->breakwater.floating_ctx = fb;
    return LW_OK;
}

void lw_floating_breakwater_free(lw_floating_breakwater *fb)
{
    if (fb)
        lw_motion_run_free(&fb->run);
}

/* floating_breakwater.h: the floating-breakwater T(omega) and R(omega) of the wave field
 * (wavefield.h, breakwater.type floating) from the case's own section, body and mooring:
 * one hydrodynamic + motion solve per frequency serves both (the wave field asks for R and T
 * of the same omega in turn). */
#ifndef LW_FLOATING_BREAKWATER_H
#define LW_FLOATING_BREAKWATER_H

#include "motion_run.h"
#include "wavefield.h"

typedef struct lw_floating_breakwater {
    lw_motion_run run;     /* the case's motion run, without response statistics */
    double omega;          /* of the cached point, 0: none */
    lw_motion_point point;
} lw_floating_breakwater;

/* Compute the motion run and point p's floating callbacks at fb (which must stay in place
 * while p is used).  On error fb holds nothing to free. */
int lw_floating_breakwater_attach(const lw_case *c, lw_floating_breakwater *fb,
                                  lw_wavefield_params *p, lw_error *err);
void lw_floating_breakwater_free(lw_floating_breakwater *fb);

#endif

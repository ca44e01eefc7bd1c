/* hydro_output.h: the writer of DIR/coefficients.csv (README "Output files"): one row per
 * frequency of a sweep, the nondimensional frequency omega^2 B / 2g from the given
 * breadth and gravity, and each row's health (health.h). */
#ifndef LW_HYDRO_OUTPUT_H
#define LW_HYDRO_OUTPUT_H

#include "lw_error.h"
#include "hydro_types.h"

/* Write DIR/coefficients.csv atomically (all rows or no file). */
int lw_write_coefficients(const char *dir, const lw_hydro_point *points, int n, double breadth,
                          double gravity, lw_error *err);

#endif

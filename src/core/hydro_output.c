/* hydro_output.c: DIR/coefficients.csv, the hydrodynamic coefficients of a sweep
 * (hydro_output.h), beside the hydro_types.h data it writes. */
#include "hydro_output.h"

#include <complex.h>

#include "csv.h"
#include "health.h"

static const char coefficients_header[] =
    "f_hz,omega,k0,mu_11,mu_12,mu_13,mu_21,mu_22,mu_23,mu_31,mu_32,mu_33,"
    "lambda_11,lambda_12,lambda_13,lambda_21,lambda_22,lambda_23,lambda_31,lambda_32,lambda_33,"
    "F1_re,F1_im,F2_re,F2_im,F3_re,F3_im,R_re,R_im,T_re,T_im,energy_residual,"
    "nondim_freq,Kr,Kt,F1_abs,F2_abs,F3_abs,solver_residual,symmetry_residual,health";

int lw_write_coefficients(const char *dir, const lw_hydro_point *points, int n, double breadth,
                          double gravity, lw_error *err)
{
    lw_csv *csv = NULL;
    LW_TRY(lw_csv_open(&csv, dir, "coefficients.csv", coefficients_header, err));
    for (int i = 0; i < n; ++i) {
        const lw_hydro_point *p = &points[i];
        lw_csv_num(csv, p->f_hz);
        lw_csv_num(csv, p->omega);
        lw_csv_num(csv, p->k0);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                lw_csv_num(csv, p->added_mass[k][j]);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                lw_csv_num(csv, p->radiation_damping[k][j]);
        for (int j = 0; j < 3; ++j) {
            lw_csv_num(csv, creal(p->exciting_force[j]));
            lw_csv_num(csv, cimag(p->exciting_force[j]));
        }
        lw_csv_num(csv, creal(p->reflection));
        lw_csv_num(csv, cimag(p->reflection));
        lw_csv_num(csv, creal(p->transmission));
        lw_csv_num(csv, cimag(p->transmission));
        lw_csv_num(csv, p->energy_residual);
        lw_csv_num(csv, p->omega * p->omega * breadth / (2.0 * gravity));
        lw_csv_num(csv, cabs(p->reflection));
        lw_csv_num(csv, cabs(p->transmission));
        for (int j = 0; j < 3; ++j)
            lw_csv_num(csv, cabs(p->exciting_force[j]));
        lw_csv_num(csv, p->solver_residual);
        lw_hydro_health h;
        lw_hydro_health_check(p, &h);
        lw_csv_num(csv, h.symmetry_residual);
        lw_csv_str(csv, h.flags[0] ? h.flags : "ok");
        lw_csv_end_row(csv);
    }
    return lw_csv_commit(&csv, err);
}

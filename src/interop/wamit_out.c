/* wamit_out.c: WAMIT's numeric output files for the 3D body of length L made of the section
 * (WAMIT User Manual v7, section 4.2 "numeric output files"): PREFIX.1 added mass and damping,
 * PREFIX.3 the diffraction exciting forces (modulus, phase, real, imaginary), PREFIX.hst the
 * hydrostatic restoring.  Nondimensional as WAMIT writes them, with ULEN = L_u:
 *   A_ij / (rho L_u^k),  B_ij / (rho omega L_u^k),   k = 3, 4, 5 for i, j both translations,
 *                                                    one of each, both rotations;
 *   X_i / (rho g a L_u^m),                           m = 2 (forces), 3 (moments);
 *   C_ij / (rho g L_u^k),                            k = 2, 3, 4 (one power of length less
 *                                                    than the added mass: C is a force per
 *                                                    length, not a mass).
 * WAMIT's complex amplitudes are for e^{+i omega t}: X_wamit = conj(X_leeward), so its phase
 * is a phase lead.  WAMIT's normals point into the body; A, B, X and C are the physical
 * forces of the modes and do not depend on that choice (docs/interop.md).  Modes: sway -> 1,
 * heave -> 3, roll -> 5 (pitch = -roll); the other modes are not written (a 2D section has
 * none).  Periods in seconds, one block per case frequency in the case's order; no zero- or
 * infinite-period rows (PER = 0 / -1), which leeward does not compute. */
#include "interop.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "csv.h"

/* 1 for a translation (surge, heave), 0 for the rotation (pitch) of the section's mode */
static int is_translation(int j) { return j != LW_ROLL; }

static int open_file(const char *dir, const char *prefix, const char *ext, FILE **fp,
                     char *final, size_t fsize, char *tmp, size_t tsize, lw_error *err)
{
    LW_TRY(lw_wamit_check_prefix(prefix, err));
    if (snprintf(final, fsize, "%s/%s%s", dir, prefix, ext) >= (int)fsize)
        return lw_fail(err, LW_EINVAL, "output path too long");
    return lw_atomic_open(fp, final, tmp, tsize, err);
}

static int check_meta(const lw_interop_meta *m, lw_error *err)
{
    if (!(m->body_length > 0) || !isfinite(m->body_length))
        return lw_fail(err, LW_EINVAL, "the WAMIT files describe a 3D body: give its length "
                       "(body.length, or section.length for the hydro command)");
    if (!(m->wamit_ulen > 0) || !isfinite(m->wamit_ulen))
        return lw_fail(err, LW_EINVAL, "output.wamit_ulen must be > 0 m");
    return LW_OK;
}

int lw_wamit_write_coefficients(const char *dir, const char *prefix, const lw_interop_meta *m,
                                const lw_hydro_point *p, int n, lw_error *err)
{
    LW_TRY(check_meta(m, err));
    double rho = m->water.density, g = m->water.gravity, L = m->body_length, u = m->wamit_ulen;
    char final[4200], tmp[4200];
    FILE *fp = NULL;
    LW_TRY(open_file(dir, prefix, ".1", &fp, final, sizeof final, tmp, sizeof tmp, err));
    for (int i = 0; i < n; ++i) {
        double per = 2.0 * M_PI / p[i].omega;
        for (int a = 0; a < 3; ++a)     /* influenced, WAMIT's I */
            for (int b = 0; b < 3; ++b) { /* radiating, WAMIT's J */
                int k = 3 + !is_translation(a) + !is_translation(b);
                double s = lw_interop_dof_sign[a] * lw_interop_dof_sign[b] * L / (rho * pow(u, k));
                fprintf(fp, "%16.9E %5d %5d %16.9E %16.9E\n", per, lw_interop_wamit_mode[a],
                        lw_interop_wamit_mode[b], s * p[i].added_mass[a][b],
                        s * p[i].radiation_damping[a][b] / p[i].omega);
            }
    }
    LW_TRY(lw_atomic_commit(fp, tmp, final, err));
    LW_TRY(open_file(dir, prefix, ".3", &fp, final, sizeof final, tmp, sizeof tmp, err));
    for (int i = 0; i < n; ++i) {
        double per = 2.0 * M_PI / p[i].omega;
        for (int a = 0; a < 3; ++a) {
            int k = is_translation(a) ? 2 : 3;
            double s = lw_interop_dof_sign[a] * L / (rho * g * pow(u, k));
            double complex x = conj(s * p[i].exciting_force[a]); /* e^{+i omega t} */
            fprintf(fp, "%16.9E %12.6f %5d %16.9E %12.6f %16.9E %16.9E\n", per, 0.0,
                    lw_interop_wamit_mode[a], cabs(x), carg(x) * 180.0 / M_PI, creal(x),
                    cimag(x));
        }
    }
    return lw_atomic_commit(fp, tmp, final, err);
}

int lw_wamit_write_hst(const char *dir, const char *prefix, const lw_interop_meta *m,
                       const double restoring[3][3], lw_error *err)
{
    LW_TRY(check_meta(m, err));
    double rho = m->water.density, g = m->water.gravity, u = m->wamit_ulen;
    char final[4200], tmp[4200];
    FILE *fp = NULL;
    LW_TRY(open_file(dir, prefix, ".hst", &fp, final, sizeof final, tmp, sizeof tmp, err));
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            int k = 2 + !is_translation(a) + !is_translation(b);
            double s = lw_interop_dof_sign[a] * lw_interop_dof_sign[b] / (rho * g * pow(u, k));
            fprintf(fp, "%5d %5d %16.9E\n", lw_interop_wamit_mode[a], lw_interop_wamit_mode[b],
                    s * restoring[a][b]);
        }
    return lw_atomic_commit(fp, tmp, final, err);
}

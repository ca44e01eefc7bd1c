/* interop.c: what the NetCDF and WAMIT writers share: the mapping of the section's modes onto
 * a 3D body's (docs/interop.md), the Froude-Krylov force on the wetted contour, the check of
 * a WAMIT file prefix. */
#include "interop.h"
#include "version.h"

#include <math.h>
#include <string.h>

const char *lw_interop_version(void) { return LW_VERSION; }

const char *const lw_interop_dof_label[3] = {"Surge", "Heave", "Pitch"};
const int lw_interop_wamit_mode[3] = {1, 3, 5};
/* x and z stay; the 3D axes are right-handed with y = z x x along the breakwater, so a
 * rotation about +y moves a point by dx = +t (z - z_c), dz = -t (x - x_c): minus the roll of
 * docs/conventions.md (dx = -t (z - z_c), dz = +t (x - x_c)). */
const double lw_interop_dof_sign[3] = {1.0, 1.0, -1.0};

/* cosh k(z+h) / cosh kh without overflow for large kh (z <= 0) */
static double depth_factor(double k, double z, double h)
{
    return (exp(k * z) + exp(-k * (z + 2.0 * h))) / (1.0 + exp(-2.0 * k * h));
}

int lw_interop_froude_krylov(const lw_interop_meta *m, double k0, double complex fk[3],
                             lw_error *err)
{
    /* 6-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30) */
    static const double gx[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                 0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
    static const double gw[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                 0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
    fk[0] = fk[1] = fk[2] = 0.0;
    if (!m->contour || m->n_contour <= 0)
        return lw_fail(err, LW_EINVAL, "Froude-Krylov force: the section has no wetted contour");
    double h = m->water.depth, rg = m->water.density * m->water.gravity;
    /* The segments' direction is not known: with n the right-hand normal of each segment,
     * \int_S z n_z dS over the wetted surface is +A (the displaced area) when n points out of
     * the body into the fluid (divergence theorem, the waterplane at z = 0 adds nothing). */
    double volume = 0.0;
    for (int s = 0; s < m->n_contour; ++s) {
        const double *g = m->contour + 4 * s;
        double dx = g[2] - g[0]; /* right-hand normal (dz, -dx) times the length */
        volume += 0.5 * (g[1] + g[3]) * (-dx);
    }
    double orient = volume >= 0.0 ? 1.0 : -1.0;
    double complex f[3] = {0, 0, 0};
    for (int s = 0; s < m->n_contour; ++s) {
        const double *g = m->contour + 4 * s;
        double dx = g[2] - g[0], dz = g[3] - g[1];
        double len = hypot(dx, dz);
        if (len == 0.0)
            continue;
        double nx = orient * dz / len, nz = -orient * dx / len;
        int pieces = (int)ceil(fabs(k0 * dx) / 0.5) + (int)ceil(fabs(k0 * dz) / 0.5);
        if (pieces < 1)
            pieces = 1;
        for (int q = 0; q < pieces; ++q)
            for (int i = 0; i < 6; ++i) {
                double t = (q + 0.5 * (gx[i] + 1.0)) / pieces;
                double x = g[0] + t * dx, z = g[1] + t * dz;
                double w = gw[i] * 0.5 * len / pieces;
                double complex p = rg * depth_factor(k0, fmin(z, 0.0), h) * cexp(I * k0 * x);
                double n3 = (x - m->rotation_x) * nz - (z - m->rotation_z) * nx;
                f[0] -= w * p * nx;
                f[1] -= w * p * nz;
                f[2] -= w * p * n3;
            }
    }
    for (int j = 0; j < 3; ++j)
        fk[j] = f[j];
    return LW_OK;
}

int lw_wamit_check_prefix(const char *prefix, lw_error *err)
{
    if (!prefix || !*prefix)
        return lw_fail(err, LW_EINVAL, "--wamit needs a file prefix (e.g. --wamit pontoon)");
    size_t n = strlen(prefix);
    if (n > 200)
        return lw_fail(err, LW_EINVAL, "the WAMIT prefix is longer than 200 characters");
    if (prefix[0] == '.')
        return lw_fail(err, LW_EINVAL, "the WAMIT prefix '%s' starts with '.': give a plain "
                       "file name (the files go into the output folder)", prefix);
    for (size_t i = 0; i < n; ++i) {
        unsigned char ch = (unsigned char)prefix[i];
        if (ch == '/' || ch < 0x21 || ch > 0x7e)
            return lw_fail(err, LW_EINVAL, "the WAMIT prefix must be a plain file name of "
                           "printable characters without '/' or spaces (it names "
                           "DIR/PREFIX.1, .3, .hst in the output folder)");
    }
    return LW_OK;
}

/* mooring.c: line groups on a body, solved at rest, and their body stiffness, static
 * force and tension sensitivity (see mooring.h for the derivation). */
#include "mooring.h"

#include <math.h>
#include <string.h>

#include "lw_alloc.h"

struct lw_mooring {
    int n_lines;
    double x_c, z_c;            /* roll centre */
    lw_line_spec *specs;        /* [n_lines] copies of the definitions */
    lw_line_state *states;      /* [n_lines] one line of each group, at rest */
    double (*group_stiffness)[3][3]; /* [n_lines] count x single-line body stiffness */
    double (*tension_sensitivity)[3]; /* [n_lines] one line */
    double stiffness[3][3];     /* sum over groups */
    double static_force[3];     /* sum over groups */
};

/* Body stiffness, tension sensitivity and generalised force of ONE line (mooring.h). */
static void line_body_terms(const lw_line_spec *spec, const lw_line_state *st, double x_c,
                            double z_c, double K[3][3], double dT[3], double Q[3])
{
    const double rx = spec->fairlead_x - x_c, rz = spec->fairlead_z - z_c;
    /* fairlead displacement per unit (sway, heave, roll): dp = G xi */
    const double G[2][3] = {{1.0, 0.0, -rz}, {0.0, 1.0, rx}};
    const double (*Kf)[2] = st->fairlead_stiffness;
    double KfG[2][3];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j)
            KfG[i][j] = Kf[i][0] * G[0][j] + Kf[i][1] * G[1][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            K[i][j] = G[0][i] * KfG[0][j] + G[1][i] * KfG[1][j];
    /* geometric term: d(r' x f)/dtheta with f held = -(r . f), so K_33 gains +r . f */
    const double fx = st->force_x, fz = st->force_z;
    K[2][2] += rx * fx + rz * fz;
    /* T = |f|: dT/dp = f . df/dp / T = -(f^T K_f) / T, then chain with G */
    const double T = st->tension_fairlead;
    for (int j = 0; j < 3; ++j)
        dT[j] = (T > 0.0) ? -(fx * KfG[0][j] + fz * KfG[1][j]) / T : 0.0;
    Q[0] = fx;
    Q[1] = fz;
    Q[2] = rx * fz - rz * fx;
}

int lw_mooring_create(lw_mooring **m, const lw_line_spec *lines, int n_lines, double x_c,
                      double z_c, lw_error *err)
{
    if (!m)
        return lw_fail_key(err, LW_EINVAL, "mooring", "mooring: no handle to create (NULL)");
    *m = NULL;
    if (n_lines < 0 || (n_lines > 0 && !lines))
        return lw_fail_key(err, LW_EINVAL, "mooring",
                           "mooring: %d line definitions at %p (need n >= 0 and "
                           "a non-NULL array when n > 0)", n_lines, (const void *)lines);
    if (!isfinite(x_c) || !isfinite(z_c))
        return lw_fail_key(err, LW_EPHYSICS, "mooring",
                           "mooring: rotation centre (%g, %g) must be finite", x_c,
                           z_c);
    lw_mooring *mo = lw_calloc(1, sizeof *mo);
    if (!mo)
        return lw_fail_key(err, LW_ENOMEM, "mooring", "mooring: out of memory");
    mo->n_lines = n_lines;
    mo->x_c = x_c;
    mo->z_c = z_c;
    size_t n = (size_t)n_lines;
    mo->specs = lw_calloc(n, sizeof *mo->specs);
    mo->states = lw_calloc(n, sizeof *mo->states);
    mo->group_stiffness = lw_calloc(n, sizeof *mo->group_stiffness);
    mo->tension_sensitivity = lw_calloc(n, sizeof *mo->tension_sensitivity);
    if (!mo->specs || !mo->states || !mo->group_stiffness || !mo->tension_sensitivity) {
        lw_mooring_free(&mo);
        return lw_fail_key(err, LW_ENOMEM, "mooring",
                           "mooring: out of memory for %d lines", n_lines);
    }
    for (int i = 0; i < n_lines; ++i) {
        mo->specs[i] = lines[i];
        int status = lw_catenary_solve(&mo->specs[i], 0.0, 0.0, &mo->states[i], err);
        if (status < 0) {
            lw_mooring_free(&mo);
            lw_error_prefix(err, "mooring line %d: ", i + 1);
            return status;
        }
        double K[3][3], Q[3];
        line_body_terms(&mo->specs[i], &mo->states[i], x_c, z_c, K, mo->tension_sensitivity[i],
                        Q);
        const double count = mo->specs[i].count;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                mo->group_stiffness[i][r][c] = count * K[r][c];
                mo->stiffness[r][c] += count * K[r][c];
            }
            mo->static_force[r] += count * Q[r];
        }
    }
    *m = mo;
    return LW_OK;
}

void lw_mooring_free(lw_mooring **m)
{
    if (!m || !*m)
        return;
    lw_free((*m)->specs);
    lw_free((*m)->states);
    lw_free((*m)->group_stiffness);
    lw_free((*m)->tension_sensitivity);
    lw_free(*m);
    *m = NULL;
}

int lw_mooring_n_lines(const lw_mooring *m) { return m ? m->n_lines : 0; }

const lw_line_spec *lw_mooring_line_spec(const lw_mooring *m, int i)
{
    return (m && i >= 0 && i < m->n_lines) ? &m->specs[i] : NULL;
}

const lw_line_state *lw_mooring_line(const lw_mooring *m, int i)
{
    return (m && i >= 0 && i < m->n_lines) ? &m->states[i] : NULL;
}

void lw_mooring_rotation_centre(const lw_mooring *m, double *x_c, double *z_c)
{
    if (x_c)
        *x_c = m ? m->x_c : 0.0;
    if (z_c)
        *z_c = m ? m->z_c : 0.0;
}

void lw_mooring_stiffness(const lw_mooring *m, double K[3][3])
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            K[r][c] = m ? m->stiffness[r][c] : 0.0;
}

void lw_mooring_line_stiffness(const lw_mooring *m, int i, double K[3][3])
{
    int ok = m && i >= 0 && i < m->n_lines;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            K[r][c] = ok ? m->group_stiffness[i][r][c] : 0.0;
}

void lw_mooring_tension_sensitivity(const lw_mooring *m, int i, double dT_dxi[3])
{
    int ok = m && i >= 0 && i < m->n_lines;
    for (int j = 0; j < 3; ++j)
        dT_dxi[j] = ok ? m->tension_sensitivity[i][j] : 0.0;
}

void lw_mooring_static_force(const lw_mooring *m, double F[3])
{
    for (int j = 0; j < 3; ++j)
        F[j] = m ? m->static_force[j] : 0.0;
}

double lw_mooring_line_utilisation(const lw_mooring *m, int i)
{
    const lw_line_spec *sp = lw_mooring_line_spec(m, i);
    const lw_line_state *st = lw_mooring_line(m, i);
    if (!sp || !st || !(sp->breaking_load > 0))
        return NAN;
    return st->tension_fairlead / sp->breaking_load;
}

/* viscous.c: the separation model of sharp-cornered sections (formulas and sources in
 * viscous.h), corner detection on the wetted contour and skin friction along it. */
#include "viscous.h"

#include <math.h>
#include <string.h>

/* Delany & Sorensen (1953) sharp-cornered rectangles in steady flow, C_D against l/D (l along
 * the flow, D across), as tabulated in DNV-RP-C205 (2010) Table 6-1 */
static const double cd_ratio[] = {0.1, 0.5, 0.65, 1.0, 2.0, 3.0, 6.0};
static const double cd_value[] = {1.9, 2.5, 2.9, 2.2, 1.6, 1.3, 0.9};
#define CD_N 7

double lw_viscous_rectangle_cd(double r, int *clamped)
{
    if (clamped)
        *clamped = 0;
    if (!(r > cd_ratio[0]) || !(r < cd_ratio[CD_N - 1])) {
        if (clamped && (r < cd_ratio[0] || r > cd_ratio[CD_N - 1] || !isfinite(r)))
            *clamped = 1;
        return r >= cd_ratio[CD_N - 1] ? cd_value[CD_N - 1] : cd_value[0];
    }
    int i = 0;
    while (i + 2 < CD_N && r > cd_ratio[i + 1])
        ++i;
    double t = (r - cd_ratio[i]) / (cd_ratio[i + 1] - cd_ratio[i]);
    return cd_value[i] + t * (cd_value[i + 1] - cd_value[i]);
}

/* vertices shared by two segments where the contour turns by more than the threshold */
static int detect_corners(const double *seg, int n, double scale, double *cx, double *cz,
                          int cap)
{
    const double tol = 1e-7 * scale;
    const double cos_limit = cos(LW_VISCOUS_CORNER_ANGLE_DEG * M_PI / 180.0);
    int found = 0;
    for (int a = 0; a < n; ++a)
        for (int ea = 0; ea < 2; ++ea) {
            double vx = seg[4 * a + 2 * ea], vz = seg[4 * a + 2 * ea + 1];
            if (vz > -tol)
                continue; /* on or above the waterline: not a separation corner */
            double ax = seg[4 * a + 2 * (1 - ea)] - vx, az = seg[4 * a + 2 * (1 - ea) + 1] - vz;
            for (int b = a + 1; b < n; ++b)
                for (int eb = 0; eb < 2; ++eb) {
                    double wx = seg[4 * b + 2 * eb], wz = seg[4 * b + 2 * eb + 1];
                    if (fabs(wx - vx) > tol || fabs(wz - vz) > tol)
                        continue;
                    double bx = seg[4 * b + 2 * (1 - eb)] - vx,
                           bz = seg[4 * b + 2 * (1 - eb) + 1] - vz;
                    double la = hypot(ax, az), lb = hypot(bx, bz);
                    if (!(la > 0 && lb > 0))
                        continue;
                    /* the angle between the two segments at the vertex: pi on a straight
                     * contour, pi/2 at a right-angled corner */
                    double c = (ax * bx + az * bz) / (la * lb);
                    if (c > cos_limit && found < cap) {
                        int dup = 0;
                        for (int k = 0; k < found; ++k)
                            dup |= fabs(cx[k] - vx) <= tol && fabs(cz[k] - vz) <= tol;
                        if (!dup) {
                            cx[found] = vx;
                            cz[found] = vz;
                            found++;
                        }
                    }
                }
        }
    return found;
}

int lw_viscous_separation(lw_viscous_model *m, const lw_viscous_params *p,
                          const double *seg, int n_seg, const double *corners, int n_given,
                          lw_error *err)
{
    memset(m, 0, sizeof *m);
    if (!(p->density > 0) || !(isfinite(p->kinematic_viscosity) && p->kinematic_viscosity > 0) ||
        !(p->length > 0))
        return lw_fail(err, LW_EINVAL,
                       "separation model: density %g, kinematic viscosity %g, length %g (all "
                       "must be > 0)",
                       p->density, p->kinematic_viscosity, p->length);
    if (n_seg < 1)
        return lw_fail(err, LW_EINVAL, "separation model: the section has no wetted contour");
    m->p = *p;
    double scale = 0;
    for (int i = 0; i < 4 * n_seg; ++i)
        scale = fmax(scale, fabs(seg[i]));
    if (corners && n_given > 0) {
        if (n_given > LW_VISCOUS_MAX_CORNERS)
            return lw_fail_key(err, LW_EINVAL, "damping.corners",
                               "damping.corners: %d corners (at most %d)", n_given,
                               LW_VISCOUS_MAX_CORNERS);
        for (int k = 0; k < n_given; ++k) {
            m->corner_x[k] = corners[2 * k];
            m->corner_z[k] = corners[2 * k + 1];
        }
        m->n_corners = n_given;
        m->corners_given = 1;
    } else {
        m->n_corners = detect_corners(seg, n_seg, scale, m->corner_x, m->corner_z,
                                      LW_VISCOUS_MAX_CORNERS);
    }
    if (m->n_corners < 2)
        return lw_fail(err, LW_ENOTSUP,
                       "separation model: %d sharp submerged corner%s found on the section "
                       "(contour angle below %g deg); the model is for sharp-cornered sections "
                       "(give damping.corners if the mesh rounds them, or use damping.quadratic)",
                       m->n_corners, m->n_corners == 1 ? "" : "s", LW_VISCOUS_CORNER_ANGLE_DEG);
    /* the outermost corners span the breadth B; d the deepest corner below still water */
    double xmin = INFINITY, xmax = -INFINITY, zmin = INFINITY;
    for (int k = 0; k < m->n_corners; ++k) {
        xmin = fmin(xmin, m->corner_x[k]);
        xmax = fmax(xmax, m->corner_x[k]);
        zmin = fmin(zmin, m->corner_z[k]);
    }
    m->breadth = xmax - xmin;
    m->draft = -zmin;
    if (!(m->breadth > 0) || !(m->draft > 0))
        return lw_fail(err, LW_EINVAL,
                       "separation model: corners span breadth %g m at depth %g m (both must be "
                       "> 0: corners below the waterline, apart in x)",
                       m->breadth, m->draft);
    double bwl = p->waterline_right - p->waterline_left;
    if (fabs(m->breadth - bwl) > 0.01 * bwl)
        m->flags |= LW_VISCOUS_NOT_RECTANGULAR;

    const double rho = p->density, L = p->length, d = m->draft, B = m->breadth;
    /* roll: Ikeda, Fujiwara & Katayama (1993), OG positive downward */
    double h0 = B / (2.0 * d), og_d = -p->z_c / d;
    m->b2[2] = 0.75 * rho * L * pow(d, 4) * (h0 * h0 + 1.0 - og_d) *
               (h0 * h0 + (1.0 - og_d) * (1.0 - og_d));
    /* sway: the section with its free-surface image, 2d across, B along the flow */
    int c1 = 0, c2 = 0;
    m->cd_sway = lw_viscous_rectangle_cd(B / (2.0 * d), &c1);
    m->b2[0] = 0.5 * rho * m->cd_sway * d * L;
    /* heave: B across, d along the flow */
    m->cd_heave = lw_viscous_rectangle_cd(d / B, &c2);
    m->b2[1] = 0.5 * rho * m->cd_heave * B * L;
    if (c1 || c2)
        m->flags |= LW_VISCOUS_CD_EXTRAPOLATED;
    /* skin friction (Stokes layer): rho L sqrt(nu/2) \int t_j^2 ds per sqrt(omega);
     * straight segments, t_j linear along each (roll) -> 3-point Gauss exact for t^2 */
    static const double gx[3] = {-0.774596669241483377, 0.0, 0.774596669241483377};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double integral[3] = {0, 0, 0};
    for (int s = 0; s < n_seg; ++s) {
        double x0 = seg[4 * s], z0 = seg[4 * s + 1], x1 = seg[4 * s + 2], z1 = seg[4 * s + 3];
        double len = hypot(x1 - x0, z1 - z0);
        if (!(len > 0))
            continue;
        double tx = (x1 - x0) / len, tz = (z1 - z0) / len;
        for (int q = 0; q < 3; ++q) {
            double u = 0.5 * (1.0 + gx[q]);
            double x = x0 + u * (x1 - x0), z = z0 + u * (z1 - z0);
            double w = 0.5 * len * gw[q];
            double t1 = tx, t2 = tz;
            double t3 = -(z - p->z_c) * tx + (x - p->x_c) * tz; /* roll: (dx, dz) = (-(z-zc), x-xc) */
            integral[0] += w * t1 * t1;
            integral[1] += w * t2 * t2;
            integral[2] += w * t3 * t3;
        }
    }
    for (int j = 0; j < 3; ++j)
        m->friction_sqrt[j] = rho * L * sqrt(0.5 * p->kinematic_viscosity) * integral[j];
    return LW_OK;
}

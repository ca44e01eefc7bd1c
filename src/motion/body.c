/* body.c: mass matrix and hydrostatic restoring of the rigid body (see body.h for the
 * derivation of every term). */
#include "body.h"

#include <math.h>
#include <string.h>

int lw_body_check(const lw_body *body, lw_error *err)
{
    if (!body)
        return lw_fail_key(err, LW_EINVAL, "body", "body: no body given");
    if (!(isfinite(body->mass) && body->mass > 0))
        return lw_fail_key(err, LW_EINVAL, "body", "body: mass = %g kg (must be > 0)", body->mass);
    if (!(isfinite(body->roll_inertia) && body->roll_inertia > 0))
        return lw_fail_key(err, LW_EINVAL, "body", "body: roll_inertia = %g kg m^2 (must be > 0)",
                           body->roll_inertia);
    if (!(isfinite(body->length) && body->length > 0))
        return lw_fail_key(err, LW_EINVAL, "body",
                           "body: length = %g m (must be > 0)", body->length);
    if (!isfinite(body->cog_x) || !isfinite(body->cog_z))
        return lw_fail_key(err, LW_EINVAL, "body", "body: centre of gravity (%g, %g) is not finite",
                           body->cog_x, body->cog_z);
    return LW_OK;
}

int lw_section_props_rectangle(double breadth, double draft, double x_centre,
                               lw_section_props *props, lw_error *err)
{
    if (!(isfinite(breadth) && breadth > 0) || !(isfinite(draft) && draft > 0) ||
        !isfinite(x_centre))
        return lw_fail(err, LW_EINVAL,
                       "rectangle section: breadth = %g m, draft = %g m (both must be > 0), "
                       "centre x = %g m",
                       breadth, draft, x_centre);
    memset(props, 0, sizeof *props);
    props->displaced_area = breadth * draft;
    props->centre_of_buoyancy_x = x_centre;
    props->centre_of_buoyancy_z = -0.5 * draft;
    props->waterline_left = x_centre - 0.5 * breadth;
    props->waterline_right = x_centre + 0.5 * breadth;
    props->waterplane_breadth = breadth;
    props->n_waterplane_segments = 1;
    props->waterplane_area = breadth;
    props->waterplane_centre_x = x_centre;
    props->waterplane_inertia = breadth * breadth * breadth / 12.0;
    return LW_OK;
}

int lw_body_mass_matrix(const lw_body *body, double x_c, double z_c, double mass_matrix[3][3],
                        lw_error *err)
{
    LW_TRY(lw_body_check(body, err));
    if (!isfinite(x_c) || !isfinite(z_c))
        return lw_fail(err, LW_EINVAL, "rotation centre (%g, %g) is not finite", x_c, z_c);
    double m = body->mass;
    double dx = body->cog_x - x_c, dz = body->cog_z - z_c; /* lever of G about the centre */
    mass_matrix[0][0] = m;
    mass_matrix[0][1] = 0.0;
    mass_matrix[0][2] = -m * dz;
    mass_matrix[1][0] = 0.0;
    mass_matrix[1][1] = m;
    mass_matrix[1][2] = m * dx;
    mass_matrix[2][0] = -m * dz;
    mass_matrix[2][1] = m * dx;
    mass_matrix[2][2] = body->roll_inertia + m * (dx * dx + dz * dz); /* parallel axes */
    return LW_OK;
}

int lw_body_hydrostatics(const lw_body *body, const lw_section_props *section,
                         const lw_water *water, double x_c, double z_c, double restoring[3][3],
                         lw_hydrostatics *info, lw_error *err)
{
    LW_TRY(lw_body_check(body, err));
    if (!section || !water)
        return lw_fail(err, LW_EINVAL, "hydrostatics: section or water missing");
    /* the waterplane area (sum of the hulls' waterline segments), not the overall breadth:
     * the two differ for a twin hull */
    double A = section->displaced_area, Bwp = section->waterplane_area;
    double Iwp = section->waterplane_inertia;
    if (!(isfinite(A) && A > 0) || !(isfinite(Bwp) && Bwp > 0) || !(isfinite(Iwp) && Iwp > 0))
        return lw_fail(err, LW_EINVAL,
                       "hydrostatics: displaced area %g m^2, waterplane area %g m^2/m, "
                       "waterplane inertia %g m^3 (all must be > 0)",
                       A, Bwp, Iwp);
    if (!(water->density > 0) || !(water->gravity > 0))
        return lw_fail(err, LW_EINVAL, "hydrostatics: density %g, gravity %g (must be > 0)",
                       water->density, water->gravity);
    if (!isfinite(x_c) || !isfinite(z_c))
        return lw_fail(err, LW_EINVAL, "rotation centre (%g, %g) is not finite", x_c, z_c);
    double rho_g = water->density * water->gravity, L = body->length;
    double xf = section->waterplane_centre_x - x_c; /* waterplane centre about x_c */
    double zB = section->centre_of_buoyancy_z - z_c, zG = body->cog_z - z_c;
    memset(restoring, 0, 9 * sizeof restoring[0][0]);
    restoring[1][1] = rho_g * Bwp * L;
    restoring[1][2] = restoring[2][1] = rho_g * Bwp * xf * L;
    restoring[2][2] = rho_g * (Iwp + Bwp * xf * xf + A * zB) * L - body->mass * water->gravity * zG;
    if (info) {
        info->metacentric_radius = Iwp / A;
        info->metacentric_height =
            Iwp / A + section->centre_of_buoyancy_z - body->cog_z;
        info->displaced_mass = water->density * A * L;
        info->mass_mismatch = (body->mass - info->displaced_mass) / info->displaced_mass;
    }
    return LW_OK;
}

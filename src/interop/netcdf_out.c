/* netcdf_out.c: coefficients.nc and rao.nc in the layout of Capytaine's assemble_dataset
 * (capytaine/io/xarray.py): dimension omega with the coordinates freq, period, wavenumber,
 * wavelength along it, string coordinates radiating_dof / influenced_dof, wave_direction,
 * scalar coordinates g, rho, water_depth, forward_speed, and complex values as Capytaine's
 * separate_complex_values stores them: a leading dimension 'complex' with the labels 're', 'im'.
 * Written with the NetCDF-C library (netCDF-4 format, for the string variables); without it
 * (meson -Dnetcdf=disabled) the writers refuse.  docs/interop.md gives the conventions. */
#include "interop.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "csv.h"
#include "lw_alloc.h"

#ifdef LW_HAVE_NETCDF
#include <netcdf.h>
#endif

int lw_netcdf_available(void)
{
#ifdef LW_HAVE_NETCDF
    return 1;
#else
    return 0;
#endif
}

#ifndef LW_HAVE_NETCDF

static int no_netcdf(const char *name, lw_error *err)
{
    return lw_fail(err, LW_ENOTSUP,
                   "cannot write %s: this leeward was built without NetCDF (install "
                   "libnetcdf-dev and rebuild: meson setup build -Dnetcdf=enabled --reconfigure; "
                   "or drop --netcdf / output.netcdf)", name);
}

int lw_netcdf_write_coefficients(const char *dir, const lw_interop_meta *m,
                                 const lw_hydro_point *p, int n, lw_error *err)
{
    (void)dir, (void)m, (void)p, (void)n;
    return no_netcdf("coefficients.nc", err);
}

int lw_netcdf_write_rao(const char *dir, const lw_interop_meta *m, const lw_motion_point *mp,
                        int n, const double mass[3][3], const double restoring[3][3],
                        const double mooring[3][3], lw_error *err)
{
    (void)dir, (void)m, (void)mp, (void)n, (void)mass, (void)restoring, (void)mooring;
    return no_netcdf("rao.nc", err);
}

#else

/* One file being written: the NetCDF id, its temporary (csv.h's atomic files) and the first
 * library error met (later calls are skipped). */
typedef struct nc_file {
    int id;
    int status;
    const char *name;
    FILE *fp;
    char tmp[4200], final[4200];
} nc_file;

#define NC(f, call)                        \
    do {                                   \
        if ((f)->status == NC_NOERR)       \
            (f)->status = (call);          \
    } while (0)

static int nc_begin(nc_file *f, const char *dir, const char *name, lw_error *err)
{
    memset(f, 0, sizeof *f);
    f->name = name;
    if (snprintf(f->final, sizeof f->final, "%s/%s", dir, name) >= (int)sizeof f->final)
        return lw_fail(err, LW_EINVAL, "output path too long");
    /* the temporary's unique name is made (O_EXCL) and registered for the signal handler by
     * lw_atomic_open; the library then rewrites that file in place (NC_CLOBBER truncates
     * it), and lw_atomic_commit syncs it through the descriptor kept open and renames it */
    LW_TRY(lw_atomic_open(&f->fp, f->final, f->tmp, sizeof f->tmp, err));
    int st = nc_create(f->tmp, NC_CLOBBER | NC_NETCDF4, &f->id);
    if (st != NC_NOERR) {
        lw_atomic_abort(f->fp, f->tmp);
        f->fp = NULL;
        return lw_fail(err, LW_EIO, "cannot write '%s': %s", f->final, nc_strerror(st));
    }
    return LW_OK;
}

static int nc_finish(nc_file *f, lw_error *err)
{
    int st = nc_close(f->id);
    if (f->status == NC_NOERR)
        f->status = st;
    if (f->status != NC_NOERR) {
        lw_atomic_abort(f->fp, f->tmp);
        return lw_fail(err, LW_EIO, "writing '%s' failed: %s", f->final, nc_strerror(f->status));
    }
    return lw_atomic_commit(f->fp, f->tmp, f->final, err);
}

static void put_text(nc_file *f, int var, const char *att, const char *text)
{
    NC(f, nc_put_att_text(f->id, var, att, strlen(text), text));
}

static void put_double_att(nc_file *f, int var, const char *att, double v)
{
    NC(f, nc_put_att_double(f->id, var, att, NC_DOUBLE, 1, &v));
}

/* a double variable with long_name and units */
static int def_var(nc_file *f, const char *name, int ndims, const int *dims, const char *long_name,
                   const char *units)
{
    int var = -1;
    NC(f, nc_def_var(f->id, name, NC_DOUBLE, ndims, dims, &var));
    if (long_name)
        put_text(f, var, "long_name", long_name);
    if (units)
        put_text(f, var, "units", units);
    return var;
}

static int def_strings(nc_file *f, const char *name, int dim, const char *long_name)
{
    int var = -1;
    NC(f, nc_def_var(f->id, name, NC_STRING, 1, &dim, &var));
    if (long_name)
        put_text(f, var, "long_name", long_name);
    return var;
}

/* Dimensions and coordinates both files share. */
typedef struct common_ids {
    int d_complex, d_omega, d_rad, d_inf, d_dir;
    int v_complex, v_omega, v_freq, v_period, v_k, v_lambda, v_rad, v_inf, v_dir;
    int v_g, v_rho, v_depth, v_speed;
} common_ids;

static void define_common(nc_file *f, const lw_interop_meta *m, int n, common_ids *c)
{
    NC(f, nc_def_dim(f->id, "complex", 2, &c->d_complex));
    NC(f, nc_def_dim(f->id, "omega", (size_t)n, &c->d_omega));
    NC(f, nc_def_dim(f->id, "radiating_dof", 3, &c->d_rad));
    NC(f, nc_def_dim(f->id, "influenced_dof", 3, &c->d_inf));
    NC(f, nc_def_dim(f->id, "wave_direction", 1, &c->d_dir));
    c->v_complex = def_strings(f, "complex", c->d_complex, NULL);
    c->v_omega = def_var(f, "omega", 1, &c->d_omega, "Angular frequency", "rad/s");
    c->v_freq = def_var(f, "freq", 1, &c->d_omega, "Frequency", "Hz");
    c->v_period = def_var(f, "period", 1, &c->d_omega, "Period", "s");
    c->v_k = def_var(f, "wavenumber", 1, &c->d_omega, "Angular wavenumber", "rad/m");
    c->v_lambda = def_var(f, "wavelength", 1, &c->d_omega, "Wave length", "m");
    c->v_rad = def_strings(f, "radiating_dof", c->d_rad, "Radiating DOF");
    c->v_inf = def_strings(f, "influenced_dof", c->d_inf, "Influenced DOF");
    c->v_dir = def_var(f, "wave_direction", 1, &c->d_dir, "Wave direction", "rad");
    c->v_g = def_var(f, "g", 0, NULL, "Gravitational acceleration", "m/s^2");
    c->v_rho = def_var(f, "rho", 0, NULL, "Water density", "kg/m^3");
    c->v_depth = def_var(f, "water_depth", 0, NULL, "Water depth", "m");
    c->v_speed = def_var(f, "forward_speed", 0, NULL, "Forward speed", "m/s");

    /* global attributes (issue 18) */
    int G = NC_GLOBAL;
    put_double_att(f, G, "water_depth", m->water.depth);
    put_double_att(f, G, "rho", m->water.density);
    put_double_att(f, G, "g", m->water.gravity);
    int one = 1;
    NC(f, nc_put_att_int(f->id, G, "per_unit_length", NC_INT, 1, &one));
    if (m->body_length > 0)
        put_double_att(f, G, "body_length", m->body_length);
    put_text(f, G, "leeward_version", m->version);
    put_text(f, G, "leeward_case", m->case_source);
    char stamp[64];
    time_t now = time(NULL);
    struct tm tmv;
    if (gmtime_r(&now, &tmv) && strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &tmv))
        put_text(f, G, "creation_of_dataset", stamp);
    double centre[3] = {m->rotation_x, 0.0, m->rotation_z};
    NC(f, nc_put_att_double(f->id, G, "rotation_center", NC_DOUBLE, 3, centre));
    put_text(f, G, "time_convention",
             "x(t) = Re(X exp(-i omega t)), as Capytaine and leeward (WAMIT: exp(+i omega t))");
    put_text(f, G, "incident_wave",
             "eta = Re(a exp(i(k x - omega t))), a = 1 m, travelling along +x (wave_direction 0), "
             "phases relative to the incident crest at x = 0");
    put_text(f, G, "dof_mapping",
             "Surge = the section's sway (x); Heave = heave (z); Pitch = -roll: the right-handed "
             "rotation about +y (y = z cross x, along the breakwater) through rotation_center, "
             "the opposite sense of leeward's counter-clockwise roll (docs/interop.md)");
}

static void write_common(nc_file *f, const common_ids *c, const lw_interop_meta *m, int n,
                         const double *omega, const double *k0)
{
    NC(f, nc_enddef(f->id));
    const char *re_im[2] = {"re", "im"};
    NC(f, nc_put_var_string(f->id, c->v_complex, re_im));
    NC(f, nc_put_var_string(f->id, c->v_rad, (const char **)lw_interop_dof_label));
    NC(f, nc_put_var_string(f->id, c->v_inf, (const char **)lw_interop_dof_label));
    double zero = 0.0;
    NC(f, nc_put_var_double(f->id, c->v_dir, &zero));
    NC(f, nc_put_var_double(f->id, c->v_g, &m->water.gravity));
    NC(f, nc_put_var_double(f->id, c->v_rho, &m->water.density));
    NC(f, nc_put_var_double(f->id, c->v_depth, &m->water.depth));
    NC(f, nc_put_var_double(f->id, c->v_speed, &zero));
    for (int i = 0; i < n && f->status == NC_NOERR; ++i) {
        size_t at = (size_t)i;
        double v[5] = {omega[i], omega[i] / (2.0 * M_PI), 2.0 * M_PI / omega[i], k0[i],
                       2.0 * M_PI / k0[i]};
        int ids[5] = {c->v_omega, c->v_freq, c->v_period, c->v_k, c->v_lambda};
        for (int q = 0; q < 5; ++q)
            NC(f, nc_put_var1_double(f->id, ids[q], &at, &v[q]));
    }
}

/* a complex variable (complex, omega[, wave_direction], dof) */
static int def_complex(nc_file *f, const common_ids *c, const char *name, int with_direction,
                       int dof_dim, const char *long_name, const char *units)
{
    int dims[4] = {c->d_complex, c->d_omega, c->d_dir, dof_dim};
    if (!with_direction)
        dims[2] = dof_dim;
    int var = def_var(f, name, with_direction ? 4 : 3, dims, long_name, units);
    put_text(f, var, "coordinates", "freq period wavenumber wavelength g rho water_depth "
                                    "forward_speed");
    return var;
}

/* value of frequency i, dof j: re at [0][i][0][j], im at [1][i][0][j] */
static void put_complex(nc_file *f, int var, int ndims, int i, int j, double complex v)
{
    size_t start[4] = {0, (size_t)i, 0, (size_t)j};
    if (ndims == 3)
        start[2] = (size_t)j;
    double re = creal(v), im = cimag(v);
    NC(f, nc_put_var1_double(f->id, var, start, &re));
    start[0] = 1;
    NC(f, nc_put_var1_double(f->id, var, start, &im));
}

static int alloc_axes(int n, double **omega, double **k0, lw_error *err)
{
    *omega = lw_malloc((size_t)(n > 0 ? n : 1) * sizeof **omega);
    *k0 = lw_malloc((size_t)(n > 0 ? n : 1) * sizeof **k0);
    if (!*omega || !*k0) {
        lw_free(*omega);
        lw_free(*k0);
        return lw_fail(err, LW_ENOMEM, "out of memory for %d frequencies", n);
    }
    return LW_OK;
}

int lw_netcdf_write_coefficients(const char *dir, const lw_interop_meta *m,
                                 const lw_hydro_point *p, int n, lw_error *err)
{
    if (n <= 0)
        return lw_fail(err, LW_EINVAL, "coefficients.nc: no frequencies");
    /* the Froude-Krylov part first: nothing is created when it cannot be computed */
    double complex *fk = lw_malloc((size_t)n * 3 * sizeof *fk);
    if (!fk)
        return lw_fail(err, LW_ENOMEM, "out of memory for %d frequencies", n);
    for (int i = 0; i < n; ++i) {
        int st = lw_interop_froude_krylov(m, p[i].k0, fk + 3 * i, err);
        if (st < 0) {
            lw_free(fk);
            return st;
        }
    }
    double *omega = NULL, *k0 = NULL;
    int st = alloc_axes(n, &omega, &k0, err);
    if (st < 0) {
        lw_free(fk);
        return st;
    }
    for (int i = 0; i < n; ++i) {
        omega[i] = p[i].omega;
        k0[i] = p[i].k0;
    }
    nc_file f;
    st = nc_begin(&f, dir, "coefficients.nc", err);
    if (st == LW_OK) {
        common_ids c;
        define_common(&f, m, n, &c);
        put_text(&f, NC_GLOBAL, "leeward_contents",
                 "hydrodynamic coefficients of the 2D section per unit length (per m along the "
                 "breakwater): the 3D body of length body_length has these times body_length "
                 "(end effects not modelled); the values equal coefficients.csv with the dof "
                 "mapping applied");
        int d3[3] = {c.d_omega, c.d_rad, c.d_inf};
        int v_mu = def_var(&f, "added_mass", 3, d3, "Added mass", "kg/m, kg, kg m (per m)");
        int v_la = def_var(&f, "radiation_damping", 3, d3, "Radiation damping",
                           "kg/s/m, kg/s, kg m/s (per m)");
        put_text(&f, v_mu, "coordinates", "freq period wavenumber wavelength g rho water_depth "
                                          "forward_speed");
        put_text(&f, v_la, "coordinates", "freq period wavenumber wavelength g rho water_depth "
                                          "forward_speed");
        const char *fu = "N/m (Surge, Heave), N m/m (Pitch), per m of wave amplitude";
        int v_ex = def_complex(&f, &c, "excitation_force", 1, c.d_inf, "Excitation force", fu);
        int v_fk = def_complex(&f, &c, "Froude_Krylov_force", 1, c.d_inf, "Froude Krylov force",
                               fu);
        int v_df = def_complex(&f, &c, "diffraction_force", 1, c.d_inf, "Diffraction force", fu);
        if (m->mesh_chords)
            put_text(&f, v_fk, "leeward_note",
                     "integrated on the chords of the mesh's body edges (a curved edge as two "
                     "straight pieces); diffraction_force = excitation_force - this");
        int d2[2] = {c.d_complex, c.d_omega};
        int v_r = def_var(&f, "reflection_coefficient", 2, d2,
                          "Fixed-body reflection coefficient R (leeward)", "1");
        int v_t = def_var(&f, "transmission_coefficient", 2, d2,
                          "Fixed-body transmission coefficient T, incident wave included "
                          "(leeward)", "1");
        write_common(&f, &c, m, n, omega, k0);
        for (int i = 0; i < n && f.status == NC_NOERR; ++i) {
            const lw_hydro_point *q = &p[i];
            for (int j = 0; j < 3; ++j) /* radiating */
                for (int k = 0; k < 3; ++k) { /* influenced: leeward's [k][j] */
                    double s = lw_interop_dof_sign[j] * lw_interop_dof_sign[k];
                    size_t at[3] = {(size_t)i, (size_t)j, (size_t)k};
                    double mu = s * q->added_mass[k][j], la = s * q->radiation_damping[k][j];
                    NC(&f, nc_put_var1_double(f.id, v_mu, at, &mu));
                    NC(&f, nc_put_var1_double(f.id, v_la, at, &la));
                }
            for (int j = 0; j < 3; ++j) {
                double s = lw_interop_dof_sign[j];
                double complex ex = s * q->exciting_force[j], fkj = s * fk[3 * i + j];
                put_complex(&f, v_ex, 4, i, j, ex);
                put_complex(&f, v_fk, 4, i, j, fkj);
                put_complex(&f, v_df, 4, i, j, ex - fkj);
            }
            size_t at0[2] = {0, (size_t)i}, at1[2] = {1, (size_t)i};
            double v[4] = {creal(q->reflection), cimag(q->reflection), creal(q->transmission),
                           cimag(q->transmission)};
            NC(&f, nc_put_var1_double(f.id, v_r, at0, &v[0]));
            NC(&f, nc_put_var1_double(f.id, v_r, at1, &v[1]));
            NC(&f, nc_put_var1_double(f.id, v_t, at0, &v[2]));
            NC(&f, nc_put_var1_double(f.id, v_t, at1, &v[3]));
        }
        st = nc_finish(&f, err);
    }
    lw_free(omega);
    lw_free(k0);
    lw_free(fk);
    return st;
}

int lw_netcdf_write_rao(const char *dir, const lw_interop_meta *m, const lw_motion_point *mp,
                        int n, const double mass[3][3], const double restoring[3][3],
                        const double mooring[3][3], lw_error *err)
{
    if (n <= 0)
        return lw_fail(err, LW_EINVAL, "rao.nc: no frequencies");
    double *omega = NULL, *k0 = NULL;
    LW_TRY(alloc_axes(n, &omega, &k0, err));
    for (int i = 0; i < n; ++i) {
        omega[i] = mp[i].omega;
        k0[i] = mp[i].k0;
    }
    nc_file f;
    int st = nc_begin(&f, dir, "rao.nc", err);
    if (st == LW_OK) {
        common_ids c;
        define_common(&f, m, n, &c);
        put_text(&f, NC_GLOBAL, "leeward_contents",
                 "motions of the whole structure (length body_length) per m of wave amplitude, "
                 "the moored reflection and transmission; the values equal rao.csv with the dof "
                 "mapping applied; matrices of the whole structure about rotation_center");
        int dr[3] = {c.d_complex, c.d_omega, c.d_rad};
        int v_rao = def_var(&f, "RAO", 3, dr, "Response amplitude operator",
                            "m/m (Surge, Heave), rad/m (Pitch)");
        put_text(&f, v_rao, "coordinates", "freq period wavenumber wavelength g rho water_depth "
                                           "forward_speed");
        int d1 = c.d_omega;
        int v_kt = def_var(&f, "Kt", 1, &d1, "Moored transmission coefficient |T|", "1");
        int v_kr = def_var(&f, "Kr", 1, &d1, "Moored reflection coefficient |R|", "1");
        int d2[2] = {c.d_complex, c.d_omega};
        int v_r = def_var(&f, "reflection_coefficient", 2, d2,
                          "Moored reflection coefficient R (radiated waves included)", "1");
        int v_t = def_var(&f, "transmission_coefficient", 2, d2,
                          "Moored transmission coefficient T (incident and radiated waves)", "1");
        int dm[2] = {c.d_inf, c.d_rad};
        int v_m = def_var(&f, "inertia_matrix", 2, dm, "Inertia matrix (whole structure)",
                          "kg, kg m, kg m^2");
        int v_c = def_var(&f, "hydrostatic_stiffness", 2, dm,
                          "Hydrostatic and gravitational stiffness (whole structure)",
                          "N/m, N, N m/rad");
        int v_k = def_var(&f, "mooring_stiffness", 2, dm, "Mooring stiffness, all lines (leeward)",
                          "N/m, N, N m/rad");
        write_common(&f, &c, m, n, omega, k0);
        for (int i = 0; i < n && f.status == NC_NOERR; ++i) {
            for (int j = 0; j < 3; ++j)
                put_complex(&f, v_rao, 3, i, j, lw_interop_dof_sign[j] * mp[i].xi[j]);
            size_t at = (size_t)i;
            NC(&f, nc_put_var1_double(f.id, v_kt, &at, &mp[i].kt));
            NC(&f, nc_put_var1_double(f.id, v_kr, &at, &mp[i].kr));
            size_t at0[2] = {0, at}, at1[2] = {1, at};
            double v[4] = {creal(mp[i].reflection), cimag(mp[i].reflection),
                           creal(mp[i].transmission), cimag(mp[i].transmission)};
            NC(&f, nc_put_var1_double(f.id, v_r, at0, &v[0]));
            NC(&f, nc_put_var1_double(f.id, v_r, at1, &v[1]));
            NC(&f, nc_put_var1_double(f.id, v_t, at0, &v[2]));
            NC(&f, nc_put_var1_double(f.id, v_t, at1, &v[3]));
        }
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) {
                double s = lw_interop_dof_sign[j] * lw_interop_dof_sign[k];
                size_t at[2] = {(size_t)k, (size_t)j};
                double vm = s * mass[k][j], vc = s * restoring[k][j], vk = s * mooring[k][j];
                NC(&f, nc_put_var1_double(f.id, v_m, at, &vm));
                NC(&f, nc_put_var1_double(f.id, v_c, at, &vc));
                NC(&f, nc_put_var1_double(f.id, v_k, at, &vk));
            }
        st = nc_finish(&f, err);
    }
    lw_free(omega);
    lw_free(k0);
    return st;
}

#endif

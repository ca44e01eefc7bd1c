/* interop_cli.c: the exports of issue 18 as the commands ask for them (interop_cli.h); the
 * formats themselves are src/interop's. */
#include "interop_cli.h"

#include <stdio.h>
#include <string.h>

#include "interop.h"
#include "lw_alloc.h"
#include "summary.h"

static int wants_netcdf(const lw_case *c, const lw_cli_options *o)
{
    return o->netcdf || c->output.netcdf;
}

static const char *wamit_prefix(const lw_case *c, const lw_cli_options *o)
{
    if (o->wamit)
        return o->wamit;
    return c->output.wamit_prefix[0] ? c->output.wamit_prefix : NULL;
}

/* the structure's length: body.length, else section.length, else 0 */
static double structure_length(const lw_case *c)
{
    return c->has_body ? c->body.length : c->section.has_length ? c->section.length : 0.0;
}

int lw_interop_check_request(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    if (wants_netcdf(c, o) && !lw_netcdf_available())
        return lw_fail(err, LW_ENOTSUP,
                       "%s asks for NetCDF output, but this leeward was built without NetCDF: "
                       "install libnetcdf-dev and rebuild (meson setup build --reconfigure "
                       "-Dnetcdf=enabled), or drop %s",
                       o->netcdf ? "--netcdf" : c->source,
                       o->netcdf ? "--netcdf" : "output.netcdf from the case");
    const char *prefix = wamit_prefix(c, o);
    int has_section = c->section.shape == LW_SHAPE_RECTANGLE || c->section.shape == LW_SHAPE_MESH;
    if ((wants_netcdf(c, o) || prefix) && (!has_section || c->n_frequencies <= 0))
        return lw_fail(err, LW_EINVAL,
                       "%s: %s export the section's hydrodynamics: the case needs a section and "
                       "frequencies (nothing else is exported)",
                       c->source, wants_netcdf(c, o) && prefix ? "NetCDF and WAMIT"
                                  : prefix ? "the WAMIT files" : "the NetCDF files");
    if (prefix) {
        LW_TRY(lw_wamit_check_prefix(prefix, err));
        if (!(structure_length(c) > 0))
            return lw_fail(err, LW_EINVAL,
                           "%s: the WAMIT files describe a 3D body of the section's length: give "
                           "section.length (m) in the case, or a body with body.length",
                           c->source);
    }
    return LW_OK;
}

static void fill_meta(const lw_case *c, lw_interop_meta *m)
{
    memset(m, 0, sizeof *m);
    m->case_source = c->source;
    m->version = lw_interop_version();
    m->water = c->water;
    m->rotation_x = c->rotation_x;
    m->rotation_z = c->rotation_z;
    m->body_length = structure_length(c);
    m->wamit_ulen = c->output.wamit_ulen;
    m->mesh_chords = c->section.shape == LW_SHAPE_MESH;
}

static int write_coefficients_nc(const lw_case *c, const lw_cli_options *o,
                                 const lw_analysis *a, const lw_hydro_point *p, int n,
                                 lw_interop_meta *m, lw_error *err)
{
    double *contour = NULL;
    int n_contour = 0;
    LW_TRY(lw_analysis_body_contour(a, c, &contour, &n_contour, err));
    m->contour = contour;
    m->n_contour = n_contour;
    int st = lw_netcdf_write_coefficients(o->out_dir, m, p, n, err);
    m->contour = NULL;
    m->n_contour = 0;
    lw_free(contour);
    return st;
}

int lw_interop_write_hydro(const lw_case *c, const lw_cli_options *o, const lw_analysis *a,
                           const lw_hydro_point *p, int n, lw_error *err)
{
    lw_interop_meta m;
    fill_meta(c, &m);
    if (wants_netcdf(c, o))
        LW_TRY(write_coefficients_nc(c, o, a, p, n, &m, err));
    const char *prefix = wamit_prefix(c, o);
    if (prefix)
        LW_TRY(lw_wamit_write_coefficients(o->out_dir, prefix, &m, p, n, err));
    if (!o->quiet && (wants_netcdf(c, o) || prefix))
        printf("wrote %s/%s%s%s%s (docs/interop.md)\n", LW_SHOWN_DIR(o),
               wants_netcdf(c, o) ? "coefficients.nc" : "", wants_netcdf(c, o) && prefix ? ", " : "",
               prefix ? prefix : "", prefix ? ".1, .3" : "");
    return LW_OK;
}

int lw_interop_write_motion(const lw_case *c, const lw_cli_options *o, const lw_motion_run *r,
                            int with_coefficients, lw_error *err)
{
    lw_interop_meta m;
    fill_meta(c, &m);
    int nc = wants_netcdf(c, o);
    const char *prefix = wamit_prefix(c, o);
    if (nc && with_coefficients)
        LW_TRY(write_coefficients_nc(c, o, r->analysis, r->hydro, r->n, &m, err));
    double restoring[3][3];
    lw_motion_restoring(r->system, restoring);
    if (nc) {
        double mass[3][3], mooring[3][3];
        lw_motion_mass_matrix(r->system, mass);
        lw_motion_mooring_stiffness(r->system, mooring);
        LW_TRY(lw_netcdf_write_rao(o->out_dir, &m, r->points, r->n, mass, restoring, mooring,
                                   err));
    }
    if (prefix) {
        LW_TRY(lw_wamit_write_coefficients(o->out_dir, prefix, &m, r->hydro, r->n, err));
        LW_TRY(lw_wamit_write_hst(o->out_dir, prefix, &m, restoring, err));
    }
    if (!o->quiet && (nc || prefix))
        printf("wrote %s/%s%s%s%s (docs/interop.md)\n", LW_SHOWN_DIR(o),
               nc ? (with_coefficients ? "coefficients.nc, rao.nc" : "rao.nc") : "",
               nc && prefix ? ", " : "", prefix ? prefix : "", prefix ? ".1, .3, .hst" : "");
    return LW_OK;
}

void lw_interop_list_files(const lw_case *c, const lw_cli_options *o, lw_summary *s)
{
    lw_summary_file(s, o->out_dir, "coefficients.nc");
    lw_summary_file(s, o->out_dir, "rao.nc");
    const char *prefix = wamit_prefix(c, o);
    if (!prefix)
        return;
    static const char *const ext[3] = {".1", ".3", ".hst"};
    for (int q = 0; q < 3; ++q) {
        char name[300];
        snprintf(name, sizeof name, "%s%s", prefix, ext[q]);
        lw_summary_file(s, o->out_dir, name);
    }
}

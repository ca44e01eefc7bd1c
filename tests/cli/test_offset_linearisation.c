/* test_offset_linearisation.c: the first-order motions of a motion run are linearised about
 * the offset equilibrium under the mean drift (issue 13 point 3), checked against calculations
 * written here:
 *  1. the flume pontoon (C2 chains) in the f_p 0.96 Hz Table 3 sea: the mooring stiffness the
 *     run's motion solve uses equals the central finite difference of the total static mooring
 *     force of the exact catenaries (lw_offset_static_force, every line re-solved at the
 *     displaced, rotated fairleads) about the run's offset, and differs from the rest stiffness;
 *     the line tension amplitudes are the finite-difference tension sensitivities at the offset
 *     times the motions; the motions equal eq. 39 solved here on a system assembled with that
 *     finite-difference stiffness; rao.csv and statistics.csv say the state;
 *  2. the same pontoon in exact still-water balance (mass from the buoyancy and the lines'
 *     pull computed here) in a sea of H_s 1e-5 m (drift ~1e-10 of the C2 case): the offset is
 *     ~0 and the RAOs and K_t equal those of eq. 39 with the rest linearisation (assembled here
 *     on the run's own hydrodynamics: a sea state sizes the mesh for its band, so the run
 *     without one has other hydrodynamics) to 1e-7; the case without a sea state has no offset
 *     stage at all;
 *  3. drift.linearise_about: rest keeps the rest stiffness (bit for bit) with a sea state, and a
 *     wrong value is refused at its key with the allowed values. */
#include "cli_run.h"

#include <math.h>

#include "case_yaml.h"
#include "commands.h"
#include "dense.h"
#include "drift_run.h"
#include "harness.h"
#include "lw_alloc.h"
#include "mooring.h"
#include "motion_run.h"
#include "offset.h"

static const char case_fmt[] =
    "water: {depth: 2.35, density: 1000.0, gravity: 9.81}\n"
    "section: {shape: rectangle, breadth: 0.40, draft: 0.10}\n"
    "rotation_centre: {x: 0.0, z: 0.026}\n"
    "frequencies: {from_hz: 0.2, to_hz: 2.0, count: 37}\n"
    "method: fem\n"
    "body: {mass: %.17g, centre_of_gravity: {x: 0.0, z: 0.026}, roll_inertia: 5.33, "
    "length: 3.78}\n"
    "mooring:\n"
    "  lines:\n"
    "    - {name: seaward, count: 2, fairlead: {x: -0.15, z: -0.10}, anchor: {x: -4.26, "
    "z: -2.35}, length: 4.7, weight_in_water: 1.09}\n"
    "    - {name: lee, count: 2, fairlead: {x: 0.15, z: -0.10}, anchor: {x: 4.26, z: -2.35}, "
    "length: 4.7, weight_in_water: 1.09}\n"
    "%s";

static int read_case(lw_case *c, double mass, const char *sea, lw_error *err)
{
    char text[4096];
    snprintf(text, sizeof text, case_fmt, mass, sea);
    return lw_case_read_yaml_string(c, text, strlen(text), "offset.yaml", err);
}

/* the lines' static force only (no hydrostatics, no load) at xi */
static int mooring_force(const lw_case *c, const double xi[3], double Q[3], double T[],
                         lw_error *err)
{
    lw_offset_loads none;
    memset(&none, 0, sizeof none);
    lw_mooring *m = NULL;
    LW_TRY(lw_offset_static_force(c->lines, c->n_lines, c->rotation_x, c->rotation_z, &none, xi,
                                  Q, &m, err));
    for (int l = 0; l < c->n_lines; ++l)
        T[l] = lw_mooring_line(m, l)->tension_fairlead;
    lw_mooring_free(&m);
    return LW_OK;
}

static char *slurp(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    buf[n] = 0;
    return buf;
}

/* value of column `name` in the first data row of a CSV text */
static double csv_first_row_value(const char *text, const char *name)
{
    const char *eol = strchr(text, '\n');
    if (!eol)
        return NAN;
    int col = 0;
    const char *p = text;
    size_t len = strlen(name);
    while (p < eol) {
        const char *q = p;
        while (q < eol && *q != ',')
            ++q;
        if ((size_t)(q - p) == len && !strncmp(p, name, len))
            break;
        ++col;
        p = q + 1;
    }
    if (p >= eol)
        return NAN;
    p = eol + 1;
    for (int k = 0; k < col && p; ++k) {
        p = strchr(p, ',');
        if (p)
            ++p;
    }
    return p ? strtod(p, NULL) : NAN;
}

/* `value` of the statistics.csv row `name` */
static double stat_value(const char *text, const char *name)
{
    char key[96];
    snprintf(key, sizeof key, "\n%s,", name);
    const char *p = strstr(text, key);
    if (!p)
        return NAN;
    p = strchr(p + 1, ',');
    p = p ? strchr(p + 1, ',') : NULL;
    return p ? strtod(p + 1, NULL) : NAN;
}

static void offset_case(const char *out_dir)
{
    lw_error err = {0};
    lw_case c;
    const char *sea = "sea_state: {spectrum: bretschneider, hs: 0.045, fp_hz: 0.96}\n";
    if (read_case(&c, 150.5, sea, &err) != 0) {
        printf("case: %s\n", err.message);
        CHECK("offset case reads", 0);
        return;
    }
    lw_motion_run r;
    int st = lw_motion_run_compute(&c, 1, &r, &err);
    CHECK("motion run with a sea state", st == 0);
    if (st != 0) {
        printf("  %s\n", err.message);
        lw_case_free(&c);
        return;
    }
    const lw_drift_run *d = r.drift;
    CHECK("an offset was solved", d && d->has_offset);
    CHECK("the run is linearised at the offset", d && d->linearised_at_offset);
    CHECK("the offset fixed point settled", d && d->offset_settled);
    const double *xi = d->offset.xi;
    printf("offset sway %.6g m heave %.6g m roll %.6g rad after %d passes\n", xi[0], xi[1], xi[2],
           d->offset_passes);
    CHECK("a real offset (sway > 0.5 mm)", xi[0] > 5e-4);
    /* central finite differences of the lines' total static force about the offset */
    double K_fd[3][3], dT_fd[LW_MOTION_MAX_LINES][3];
    const double h[3] = {1e-6, 1e-6, 1e-6};
    int ok = 1;
    for (int j = 0; j < 3 && ok; ++j) {
        double xp[3] = {xi[0], xi[1], xi[2]}, xm[3] = {xi[0], xi[1], xi[2]};
        xp[j] += h[j];
        xm[j] -= h[j];
        double Qp[3], Qm[3], Tp[LW_MOTION_MAX_LINES], Tm[LW_MOTION_MAX_LINES];
        ok = mooring_force(&c, xp, Qp, Tp, &err) == 0 && mooring_force(&c, xm, Qm, Tm, &err) == 0;
        for (int i = 0; i < 3 && ok; ++i)
            K_fd[i][j] = -(Qp[i] - Qm[i]) / (2 * h[j]);
        for (int l = 0; l < c.n_lines && ok; ++l)
            dT_fd[l][j] = (Tp[l] - Tm[l]) / (2 * h[j]);
    }
    CHECK("finite differences of the static force", ok);
    double K_run[3][3], K_rest[3][3];
    lw_motion_mooring_stiffness(r.system, K_run);
    lw_mooring_stiffness(r.mooring, K_rest);
    double kscale = fabs(K_fd[0][0]) + fabs(K_fd[1][1]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            char what[96];
            snprintf(what, sizeof what, "motion stiffness K[%d][%d] = FD about the offset", i + 1,
                     j + 1);
            double sc = (i == 2 || j == 2) ? kscale * 0.3 : kscale; /* N/rad: lever ~0.3 m */
            CHECK_CLOSE(what, K_run[i][j], K_fd[i][j], 1e-5, 1e-6 * sc);
        }
    printf("sway stiffness: run %.6g, FD at the offset %.6g, at rest %.6g N/m\n", K_run[0][0],
           K_fd[0][0], K_rest[0][0]);
    CHECK("the offset stiffness differs from the rest one (> 1 %)",
          fabs(K_run[0][0] - K_rest[0][0]) > 0.01 * K_rest[0][0]);
    /* eq. 39 solved here with the FD stiffness (symmetrised) */
    lw_mooring_matrices mm;
    memset(&mm, 0, sizeof mm);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            mm.stiffness[i][j] = 0.5 * (K_fd[i][j] + K_fd[j][i]);
    mm.n_lines = c.n_lines;
    for (int l = 0; l < c.n_lines; ++l) {
        snprintf(mm.line_names[l], sizeof mm.line_names[l], "%s", c.lines[l].name);
        memcpy(mm.tension_sensitivity[l], dT_fd[l], sizeof dT_fd[l]);
    }
    lw_body body = {c.body.mass, c.body.cog_x, c.body.cog_z, c.body.roll_inertia, c.body.length};
    lw_motion *mine = NULL;
    CHECK("system with the FD stiffness",
          lw_motion_create(&mine, &body, lw_analysis_section(r.analysis), &c.water, c.rotation_x,
                           c.rotation_z, &mm, &err) == 0);
    double worst_xi = 0, worst_t = 0;
    for (int i = 0; mine && i < r.n; ++i) {
        lw_motion_point mp;
        if (lw_motion_solve(mine, &r.hydro[i], &mp, &err) != 0) {
            CHECK("solve", 0);
            break;
        }
        double sc = 0;
        for (int j = 0; j < 3; ++j)
            sc = fmax(sc, cabs(mp.xi[j]));
        for (int j = 0; j < 3; ++j)
            worst_xi = fmax(worst_xi, cabs(mp.xi[j] - r.points[i].xi[j]) / sc);
        for (int l = 0; l < c.n_lines; ++l) {
            double complex t = 0;
            for (int j = 0; j < 3; ++j)
                t += dT_fd[l][j] * r.points[i].xi[j];
            worst_t = fmax(worst_t, cabs(t - r.points[i].tension[l]) / fmax(cabs(t), 1e-3));
        }
        CHECK_CLOSE("rao.csv row linearised_at = offset", r.points[i].linearised_at[0], xi[0], 0,
                    0);
    }
    printf("worst |xi_run - xi_FD| %.2e of the largest motion; tensions %.2e\n", worst_xi,
           worst_t);
    CHECK("motions = eq. 39 with the FD stiffness at the offset (1e-5)", worst_xi < 1e-5);
    CHECK("tension amplitudes = FD dT/dxi at the offset times xi (1e-5)", worst_t < 1e-5);
    lw_motion_free(&mine);
    /* the outputs say the state */
    st = lw_motion_run_write(&r, out_dir, &err);
    CHECK("write", st == 0);
    char path[1400];
    snprintf(path, sizeof path, "%s/rao.csv", out_dir);
    const char *rao = slurp(path);
    CHECK("rao.csv read", rao != NULL);
    if (rao) {
        CHECK_CLOSE("rao.csv linearised_sway", csv_first_row_value(rao, "linearised_sway"), xi[0],
                    1e-9, 0);
        CHECK_CLOSE("rao.csv linearised_heave", csv_first_row_value(rao, "linearised_heave"),
                    xi[1], 1e-9, 0);
        CHECK_CLOSE("rao.csv linearised_roll_deg",
                    csv_first_row_value(rao, "linearised_roll_deg"), xi[2] * 180 / M_PI, 1e-9,
                    0);
    }
    snprintf(path, sizeof path, "%s/statistics.csv", out_dir);
    const char *stats = slurp(path);
    CHECK("statistics.csv read", stats != NULL);
    if (stats) {
        CHECK_CLOSE("statistics linearised_at_offset", stat_value(stats, "linearised_at_offset"),
                    1.0, 0, 0);
        CHECK_CLOSE("statistics linearised_sway", stat_value(stats, "linearised_sway"), xi[0],
                    1e-9, 0);
        CHECK_CLOSE("statistics linearised_stiffness_sway",
                    stat_value(stats, "linearised_stiffness_sway"), K_fd[0][0], 1e-5, 0);
    }
    lw_motion_run_free(&r);
    lw_case_free(&c);
}

static void balanced_case(void)
{
    lw_error err = {0};
    lw_case c;
    /* the mass that floats the body at its stated draft with the lines' pull */
    if (read_case(&c, 150.5, "", &err) != 0) {
        CHECK("balanced case reads", 0);
        return;
    }
    lw_mooring *m = NULL;
    double F[3] = {0, 0, 0};
    CHECK("lines at rest", lw_mooring_from_case(&c, &m, &err) == 0);
    if (m)
        lw_mooring_static_force(m, F);
    lw_mooring_free(&m);
    double mass = (c.water.density * 0.40 * 0.10 * c.body.length * c.water.gravity + F[1]) /
                  c.water.gravity;
    lw_case_free(&c);
    printf("balanced mass %.10g kg (stated 150.5)\n", mass);
    lw_case still, calm;
    int ok = read_case(&still, mass, "", &err) == 0;
    ok = ok && read_case(&calm, mass,
                         "sea_state: {spectrum: bretschneider, hs: 1.0e-5, fp_hz: 0.96}\n",
                         &err) == 0;
    CHECK("balanced cases read", ok);
    if (!ok)
        return;
    lw_motion_run a, b;
    int sa = lw_motion_run_compute(&still, 1, &a, &err);
    int sb = sa == 0 ? lw_motion_run_compute(&calm, 1, &b, &err) : -1;
    CHECK("both runs", sa == 0 && sb == 0);
    if (sa == 0 && sb == 0) {
        CHECK("no sea: no offset, rest linearisation", !a.drift->has_offset &&
                                                          !a.drift->linearised_at_offset);
        CHECK("tiny sea: linearised at its (tiny) offset", b.drift->linearised_at_offset);
        printf("tiny-sea offset %.3g m, %.3g m, %.3g rad\n", b.drift->offset.xi[0],
               b.drift->offset.xi[1], b.drift->offset.xi[2]);
        CHECK("tiny-sea offset ~ 0", fabs(b.drift->offset.xi[0]) < 1e-9 &&
                                         fabs(b.drift->offset.xi[1]) < 1e-9 &&
                                         fabs(b.drift->offset.xi[2]) < 1e-9);
        /* the tiny sea sizes the mesh for its band (the no-sea run's mesh differs): the rest
         * linearisation on the tiny-sea run's own hydrodynamics, assembled here */
        lw_mooring_matrices mm;
        memset(&mm, 0, sizeof mm);
        lw_mooring_stiffness(b.mooring, mm.stiffness);
        mm.n_lines = calm.n_lines;
        for (int l = 0; l < calm.n_lines; ++l) {
            snprintf(mm.line_names[l], sizeof mm.line_names[l], "%s", calm.lines[l].name);
            lw_mooring_tension_sensitivity(b.mooring, l, mm.tension_sensitivity[l]);
        }
        lw_body body = {calm.body.mass, calm.body.cog_x, calm.body.cog_z, calm.body.roll_inertia,
                        calm.body.length};
        lw_motion *rest = NULL;
        CHECK("rest system", lw_motion_create(&rest, &body, lw_analysis_section(b.analysis),
                                              &calm.water, calm.rotation_x, calm.rotation_z, &mm,
                                              &err) == 0);
        double worst = 0, worst_ref = 0;
        for (int i = 0; rest && i < b.n; ++i) {
            lw_motion_point mp;
            if (lw_motion_solve(rest, &b.hydro[i], &mp, &err) != 0)
                break;
            double sc = 0;
            for (int j = 0; j < 3; ++j)
                sc = fmax(sc, cabs(mp.xi[j]));
            for (int j = 0; j < 3; ++j)
                worst = fmax(worst, cabs(mp.xi[j] - b.points[i].xi[j]) / sc);
            worst = fmax(worst, fabs(mp.kt - b.points[i].kt));
            /* and the no-sea run (another mesh) for scale */
            for (int j = 0; j < 3 && i < a.n; ++j)
                worst_ref = fmax(worst_ref, cabs(a.points[i].xi[j] - b.points[i].xi[j]) / sc);
        }
        lw_motion_free(&rest);
        printf("zero drift: worst RAO / K_t difference from the rest linearisation %.2e (the "
               "no-sea run, whose mesh is sized for the sweep only: %.2e)\n", worst, worst_ref);
        CHECK("zero drift: the rest results (1e-7)", worst < 1e-7);
    }
    if (sa == 0)
        lw_motion_run_free(&a);
    if (sb == 0)
        lw_motion_run_free(&b);
    lw_case_free(&still);
    lw_case_free(&calm);
}

/* drift.linearise_about: rest keeps the rest linearisation with a sea state; a wrong value is
 * refused at its key */
static void rest_key(void)
{
    lw_error err = {0};
    lw_case c;
    const char *sea = "sea_state: {spectrum: bretschneider, hs: 0.045, fp_hz: 0.96}\n"
                      "drift: {linearise_about: rest}\n";
    if (read_case(&c, 150.5, sea, &err) != 0) {
        printf("case: %s\n", err.message);
        CHECK("rest case reads", 0);
        return;
    }
    lw_motion_run r;
    int st = lw_motion_run_compute(&c, 1, &r, &err);
    CHECK("motion run, linearise_about: rest", st == 0);
    if (st == 0) {
        CHECK("rest: an offset is still solved", r.drift->has_offset);
        CHECK("rest: not linearised at it", !r.drift->linearised_at_offset);
        CHECK("rest: one pass", r.drift->offset_passes == 1);
        double K_run[3][3], K_rest[3][3];
        lw_motion_mooring_stiffness(r.system, K_run);
        lw_mooring_stiffness(r.mooring, K_rest);
        CHECK("rest: the motion stiffness is the rest one",
              memcmp(K_run, K_rest, sizeof K_run) == 0);
        CHECK("rest: rao.csv linearised_at 0", r.points[0].linearised_at[0] == 0.0);
        lw_motion_run_free(&r);
    } else {
        printf("  %s\n", err.message);
    }
    lw_case_free(&c);
    const char *bad = "sea_state: {spectrum: bretschneider, hs: 0.045, fp_hz: 0.96}\n"
                      "drift: {linearise_about: sideways}\n";
    lw_error e2 = {0};
    st = read_case(&c, 150.5, bad, &e2);
    printf("bad value: %s\n", e2.message);
    CHECK("a wrong drift.linearise_about is refused at its key",
          st != 0 && strstr(e2.message, "drift.linearise_about") && strstr(e2.message, "rest") &&
              strstr(e2.message, "offset.yaml:"));
    if (st == 0)
        lw_case_free(&c);
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice (the CLI's main makes it): threaded sweeps */
    char dir[1024];
    if (cli_mkdtemp(dir, sizeof dir, "offsetlin") != 0) {
        perror("mkdtemp");
        return 1;
    }
    offset_case(dir);
    balanced_case();
    rest_key();
    cli_rm_rf(dir);
    return lw_test_finish("test_offset_linearisation");
}

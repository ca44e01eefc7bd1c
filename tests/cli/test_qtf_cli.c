/* test_qtf_cli.c: the option drift.qtf of a motion run (issue 13 point 2), on the flume
 * pontoon with the C2 chains in the f_p 0.96 Hz Table 3 sea:
 *  - the default (newman) run computes no QTF and writes no qtf.csv;
 *  - drift.qtf: full keeps every Newman figure (its statistics row lf_sway_newman equals the
 *    default run's lf_sway bit for bit: the option changes nothing else), computes the slow
 *    drift from the QTF (lf_sway differs from Newman's), says so in a warning that names the
 *    missing second-order potential part, and writes qtf.csv: the upper triangle of the
 *    table (n (n + 1) / 2 rows), its diagonal real (|im| <= 1e-9 of |re|) and equal to the
 *    mean drift of the same table of the run's first-order motions within 2e-2 of its largest
 *    value (near field vs the far field the table uses, several frequencies at the roll
 *    resonance included);
 *  - a wrong value is refused at its key with the allowed values, and so is full with the
 *    eigenfunction method (no body-surface potentials). */
#include "cli_run.h"

#include <math.h>

#include "case_yaml.h"
#include "csv.h"
#include "drift_run.h"
#include "harness.h"
#include "motion_run.h"

static const char case_fmt[] =
    "water: {depth: 2.35, density: 1000.0, gravity: 9.81}\n"
    "section: {shape: rectangle, breadth: 0.40, draft: 0.10}\n"
    "rotation_centre: {x: 0.0, z: 0.026}\n"
    "frequencies: {from_hz: 0.2, to_hz: 2.0, count: 37}\n"
    "method: fem\n"
    "body: {mass: 150.5, centre_of_gravity: {x: 0.0, z: 0.026}, roll_inertia: 5.33, "
    "length: 3.78}\n"
    "mooring:\n"
    "  lines:\n"
    "    - {name: seaward, count: 2, fairlead: {x: -0.15, z: -0.10}, anchor: {x: -4.26, "
    "z: -2.35}, length: 4.7, weight_in_water: 1.09}\n"
    "    - {name: lee, count: 2, fairlead: {x: 0.15, z: -0.10}, anchor: {x: 4.26, z: -2.35}, "
    "length: 4.7, weight_in_water: 1.09}\n"
    "sea_state: {spectrum: bretschneider, hs: 0.045, fp_hz: 0.96}\n"
    "%s";

static int read_case(lw_case *c, const char *extra, lw_error *err)
{
    char text[4096];
    snprintf(text, sizeof text, case_fmt, extra);
    return lw_case_read_yaml_string(c, text, strlen(text), "qtf.yaml", err);
}

static double stat_row(const lw_motion_run *r, const char *dir, const char *name)
{
    (void)r;
    char path[1200];
    snprintf(path, sizeof path, "%s/statistics.csv", dir);
    size_t len;
    char *text = cli_read_file(path, &len);
    double v = NAN;
    if (text) {
        char key[64];
        snprintf(key, sizeof key, "\n%s,", name);
        char *p = strstr(text, key);
        if (p) {
            p = strchr(p + 1, ',');
            p = p ? strchr(p + 1, ',') : NULL;
            if (p)
                v = strtod(p + 1, NULL);
        }
        free(text);
    }
    return v;
}

int main(void)
{
    char dir[1024], dn[1100], df[1100];
    if (cli_mkdtemp(dir, sizeof dir, "qtfcli") != 0) {
        perror("mkdtemp");
        return 1;
    }
    snprintf(dn, sizeof dn, "%s/newman", dir);
    snprintf(df, sizeof df, "%s/full", dir);
    lw_error err = {0};
    lw_case cn, cf;
    CHECK("cases read", read_case(&cn, "", &err) == 0 &&
                            read_case(&cf, "drift: {qtf: full}\n", &err) == 0);
    CHECK("default is newman", cn.drift.qtf == LW_QTF_NEWMAN && cf.drift.qtf == LW_QTF_FULL);
    lw_motion_run rn, rf;
    int sn = lw_motion_run_compute(&cn, 1, &rn, &err);
    CHECK("newman run", sn == 0);
    if (sn)
        printf("  %s\n", err.message);
    int sf = lw_motion_run_compute(&cf, 1, &rf, &err);
    CHECK("full run", sf == 0);
    if (sf)
        printf("  %s\n", err.message);
    if (sn == 0 && sf == 0) {
        int wr = lw_output_dir_prepare(dn, &err) == 0 && lw_motion_run_write(&rn, dn, &err) == 0 &&
                 lw_output_dir_prepare(df, &err) == 0 && lw_motion_run_write(&rf, df, &err) == 0;
        CHECK("written", wr);
        if (!wr)
            printf("  %s\n", err.message);
        const lw_drift_run *d = rf.drift;
        CHECK("newman: no QTF", rn.drift->qtf_sway == NULL);
        CHECK("full: QTF", d->qtf_sway != NULL);
        double lf_n = stat_row(&rn, dn, "lf_sway"), lf_f = stat_row(&rf, df, "lf_sway");
        double lf_fn = stat_row(&rf, df, "lf_sway_newman");
        printf("  lf_sway: newman %.10g, full %.10g (its Newman %.10g) m\n", lf_n, lf_f, lf_fn);
        CHECK("full: Newman's figure unchanged", lf_fn == lf_n);
        CHECK("newman run: no lf_sway_newman row", isnan(stat_row(&rn, dn, "lf_sway_newman")));
        CHECK("full: lf_sway from the QTF", isfinite(lf_f) && lf_f > 0 && lf_f != lf_n);
        CHECK_CLOSE("full: the same mean drift", d->slow.mean_force[0],
                    rn.drift->slow.mean_force[0], 0, 0);
        int warned = 0;
        for (int k = 0; k < d->n_notes; ++k)
            if (strstr(d->notes[k], "drift.qtf = full") && strstr(d->notes[k], "quadratic part") &&
                strstr(d->notes[k], "second-order potential") && strstr(d->notes[k], "NOT"))
                warned = 1;
        CHECK("full: the warning says what the QTF contains", warned);
        char path[1200];
        size_t len;
        snprintf(path, sizeof path, "%s/qtf.csv", dn);
        char *none = cli_read_file(path, &len);
        CHECK("newman: no qtf.csv", none == NULL);
        free(none);
        snprintf(path, sizeof path, "%s/qtf.csv", df);
        char *text = cli_read_file(path, &len);
        CHECK("full: qtf.csv", text != NULL);
        if (text) {
            const char *head = "omega_i,omega_j,mu,qtf_sway_re,qtf_sway_im,";
            CHECK("qtf.csv header", strncmp(text, head, strlen(head)) == 0);
            int n = d->n_table, rows = 0, diag = 0;
            double worst_im = 0, worst = 0, dmax = 0;
            char *line = strchr(text, '\n');
            while (line && line[1]) {
                ++line;
                double v[5];
                char *p = line;
                for (int k = 0; k < 5; ++k) {
                    v[k] = strtod(p, &p);
                    if (*p == ',')
                        ++p;
                }
                ++rows;
                if (v[2] == 0.0) { /* the diagonal: the mean drift per metre */
                    worst_im = fmax(worst_im, fabs(v[4]) / fmax(fabs(v[3]), 1e-300));
                    worst = fmax(worst, fabs(v[3] - creal(d->qtf_sway[(size_t)diag * n + diag]) /
                                                        cf.body.length));
                    ++diag;
                }
                line = strchr(line, '\n');
            }
            for (int i = 0; i < n; ++i)
                dmax = fmax(dmax, fabs(creal(d->qtf_sway[(size_t)i * n + i])));
            printf("  qtf.csv: %d rows, %d diagonal (table %d); diagonal vs far-field mean "
                   "drift %.3g of the largest\n", rows, diag, n, d->qtf_diag_far_rel);
            CHECK("qtf.csv: upper triangle", rows == n * (n + 1) / 2 && diag == n);
            CHECK_CLOSE("qtf.csv diagonal real", worst_im, 0.0, 0, 1e-9);
            CHECK_CLOSE("qtf.csv per metre = the run's table / L", worst, 0.0, 0,
                        1e-9 * dmax / cf.body.length);
            CHECK_CLOSE("QTF diagonal = far-field mean drift of the table", d->qtf_diag_far_rel,
                        0.0, 0, 2e-2);
            free(text);
        }
    }
    if (sn == 0)
        lw_motion_run_free(&rn);
    if (sf == 0)
        lw_motion_run_free(&rf);
    lw_case_free(&cn);
    lw_case_free(&cf);
    lw_case bad;
    lw_error e2 = {0};
    int st = read_case(&bad, "drift: {qtf: exact}\n", &e2);
    printf("bad value: %s\n", e2.message);
    CHECK("a wrong drift.qtf is refused at its key",
          st != 0 && strstr(e2.message, "drift.qtf") && strstr(e2.message, "newman") &&
              strstr(e2.message, "full") && strstr(e2.message, "qtf.yaml:"));
    if (st == 0)
        lw_case_free(&bad);
    /* the eigenfunction method has no body-surface field: refused at the key */
    char text[4096], swapped[4200];
    snprintf(text, sizeof text, case_fmt, "drift: {qtf: full}\n");
    char *m = strstr(text, "method: fem");
    CHECK("case has method: fem", m != NULL);
    if (m) {
        snprintf(swapped, sizeof swapped, "%.*smethod: eigenfunction%s", (int)(m - text), text,
                 m + strlen("method: fem"));
        lw_error e3 = {0};
        st = lw_case_read_yaml_string(&bad, swapped, strlen(swapped), "qtf.yaml", &e3);
        printf("eigenfunction: %s\n", e3.message);
        CHECK("drift.qtf: full with method: eigenfunction refused at its key",
              st != 0 && strstr(e3.message, "drift.qtf") && strstr(e3.message, "qtf.yaml:"));
        if (st == 0)
            lw_case_free(&bad);
    }
    cli_rm_rf(dir);
    return lw_test_finish("test_qtf_cli");
}

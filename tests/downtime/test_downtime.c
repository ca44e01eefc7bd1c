/* test_downtime.c: the downtime module (issue 17) against independent calculations: the
 * Rayleigh exceedance against a numerical integral of the Rayleigh density and the largest of
 * N amplitudes against a Monte Carlo of Box-Muller Gaussians; the expected maximum of a
 * bimodal (first-order + low-frequency) Gaussian process against a Monte Carlo of the process
 * in the time domain; the line-tension gradients against finite differences of the terminal's
 * nonlinear line law; the climate reader's validation (file:line messages); the embedded PIANC
 * table against the data file; a one-row climate against the terminal's own statistics; and the
 * first-order motion covariances against the test's own sums over the per-bin complex motions. */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "climate.h"
#include "criteria.h"
#include "downtime.h"
#include "dense.h"
#include "harness.h"
#include "input_file.h"
#include "lw_alloc.h"
#include "terminal.h"

/* xorshift64* and Box-Muller: the test's own random numbers */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;
static double uniform01(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return ((rng_state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0) + 1e-300;
}
static double gaussian(void)
{
    return sqrt(-2.0 * log(uniform01())) * cos(2 * M_PI * uniform01());
}

static void test_rayleigh(void)
{
    const double m0 = 0.37;
    for (int k = 1; k <= 4; ++k) {
        double x = 0.5 * k * sqrt(m0);
        /* P(A > x) = integral_x^inf (a/m0) exp(-a^2/(2 m0)) da, by the midpoint rule */
        double s = 0, top = x + 12 * sqrt(m0);
        int n = 200000;
        for (int i = 0; i < n; ++i) {
            double a = x + (top - x) * (i + 0.5) / n;
            s += a / m0 * exp(-a * a / (2 * m0));
        }
        s *= (top - x) / n;
        CHECK_CLOSE("Rayleigh exceedance = integral of the density", lw_dt_rayleigh_exceedance(x, m0),
                    s, 1e-8, 1e-12);
    }
    /* largest of N = 50 Rayleigh amplitudes sqrt(g1^2 + g2^2) sqrt(m0): Monte Carlo */
    const int N = 50, trials = 40000;
    double x = 2.6 * sqrt(m0);
    int over = 0;
    for (int t = 0; t < trials; ++t) {
        double mx = 0;
        for (int i = 0; i < N; ++i) {
            double g1 = gaussian(), g2 = gaussian(), a = sqrt(m0 * (g1 * g1 + g2 * g2) / 2.0) * M_SQRT2;
            /* A^2 = m0 (g1^2 + g2^2): the envelope of a narrow-band process of variance m0 */
            a = sqrt(m0 * (g1 * g1 + g2 * g2));
            if (a > mx)
                mx = a;
        }
        over += mx > x;
    }
    double p = (double)over / trials, se = sqrt(p * (1 - p) / trials);
    CHECK_CLOSE("P(max of 50 Rayleigh > x) against Monte Carlo (4 standard errors)",
                lw_dt_max_exceedance(x, m0, N), p, 0, 4 * se);
    CHECK_CLOSE("normal cdf(-1)", lw_dt_normal_cdf(-1.0), 0.15865525393145705, 1e-12, 0);
}

#define MC_TRIALS 100
/* mean over MC_TRIALS realisations of the largest value in D of the random-phase sum of n
 * cosines (amplitudes amp, frequencies om), sampled every 0.5 s */
static double simulate_max(const double *amp, const double *om, int n, double D)
{
    const double dt = 0.5;
    const int steps = (int)(D / dt);
    double sum_max = 0;
    double complex z[256], rot[256];
    for (int t = 0; t < MC_TRIALS; ++t) {
        for (int j = 0; j < n; ++j) {
            z[j] = amp[j] * cexp(I * 2 * M_PI * uniform01());
            rot[j] = cexp(I * om[j] * dt);
        }
        double mx = -1e300;
        for (int s = 0; s < steps; ++s) {
            double x = 0;
            for (int j = 0; j < n; ++j) {
                x += creal(z[j]);
                z[j] *= rot[j];
            }
            if (x > mx)
                mx = x;
            if ((s & 1023) == 1023) /* keep the phasors on their circles */
                for (int j = 0; j < n; ++j)
                    z[j] *= amp[j] / cabs(z[j]);
        }
        sum_max += mx;
    }
    return sum_max / MC_TRIALS;
}

/* the expected largest value in D of a Gaussian process with a wave-frequency band (T_z ~ 8 s)
 * and a resonant low-frequency band (~100 s), simulated as a random-phase sum */
static void test_expected_max_monte_carlo(void)
{
    enum { NW = 200, NL = 56 };
    double om[NW + NL], amp[NW + NL];
    double var1 = 0, varlf = 0, m2w = 0, m2l = 0;
    for (int j = 0; j < NW; ++j) { /* a PM-like band 0.08..0.25 Hz, variance 0.25 m^2 */
        /* a random frequency in each bin: equally spaced lines would repeat the record
         * every 1/df seconds (235 s for 40 lines) and sample too few independent waves */
        double f = 0.08 + 0.17 * (j + uniform01()) / NW, df = 0.17 / NW, fp = 0.1;
        double S = pow(f, -5) * exp(-1.25 * pow(fp / f, 4));
        om[j] = 2 * M_PI * f;
        amp[j] = S * df;
    }
    for (int j = 0; j < NL; ++j) { /* a resonance round 0.01 Hz */
        double f = 0.007 + 0.006 * (j + uniform01()) / NL, df = 0.006 / NL;
        double S = exp(-0.5 * pow((f - 0.01) / 0.0012, 2));
        om[NW + j] = 2 * M_PI * f;
        amp[NW + j] = S * df;
    }
    double sw = 0, sl = 0;
    for (int j = 0; j < NW; ++j)
        sw += amp[j];
    for (int j = 0; j < NL; ++j)
        sl += amp[NW + j];
    for (int j = 0; j < NW + NL; ++j) {
        double v = j < NW ? 0.25 * amp[j] / sw : 0.16 * amp[j] / sl; /* variances */
        amp[j] = sqrt(2 * v);
        double f = om[j] / (2 * M_PI);
        if (j < NW)
            var1 += v, m2w += v * f * f;
        else
            varlf += v, m2l += v * f * f;
    }
    const double D = 3 * 3600.0;
    double mc_wave = simulate_max(amp, om, NW, D), mc = simulate_max(amp, om, NW + NL, D);
    lw_downtime_params dp;
    lw_downtime_params_defaults(&dp);
    dp.motions.has[LW_DT_SWAY] = 1;
    dp.motions.limit[LW_DT_SWAY] = 1.0;
    dp.motions.peak_to_peak[LW_DT_SWAY] = 0; /* amplitude: compared with E[max] itself */
    lw_dt_loads loads;
    memset(&loads, 0, sizeof loads);
    loads.tail_mbl = 1;
    lw_dt_criteria crit;
    lw_dt_criteria_init(&crit, &dp, &loads);
    lw_dt_response r;
    memset(&r, 0, sizeof r);
    r.var1[LW_DT_SWAY] = var1;
    r.varlf[LW_DT_SWAY] = varlf;
    r.tz1[LW_DT_SWAY] = sqrt(var1 / m2w);
    r.tzlf[LW_DT_SWAY] = sqrt(varlf / m2l);
    lw_dt_row_result out, wave;
    lw_dt_evaluate(&crit, &loads, D, &r, &out);
    lw_dt_response rw = r;
    rw.varlf[LW_DT_SWAY] = 0;
    lw_dt_evaluate(&crit, &loads, D, &rw, &wave);
    printf("  expected maximum in 3 h, wave band alone: Monte Carlo %.4f m, formula %.4f m\n",
           mc_wave, wave.max[LW_DT_SWAY]);
    printf("  expected maximum in 3 h, wave + low-frequency bands: Monte Carlo %.4f m, formula "
           "%.4f m (%d realisations each)\n", mc, out.max[LW_DT_SWAY], MC_TRIALS);
    /* a single band: the up-crossing formula against the simulated process.  The formula
     * treats up-crossings as independent (Poisson), which overstates the maximum by a few
     * per cent at these levels, and the 0.5 s sampling lowers the simulated maxima by ~1 %;
     * the Monte Carlo's standard error is ~0.8 %: the formula must lie within -1 % .. +5 % */
    CHECK("wave band: the formula is not below the Monte Carlo (1 % allowance)",
          wave.max[LW_DT_SWAY] >= 0.99 * mc_wave);
    CHECK("wave band: the formula is within 5 % above the Monte Carlo",
          wave.max[LW_DT_SWAY] <= 1.05 * mc_wave);
    /* both bands: the up-crossings cluster on the low-frequency crests, so counting each as
     * independent overstates the maximum: conservative, by less than 7 % here */
    CHECK("combined process: the formula is not below the Monte Carlo (2 % allowance)",
          out.max[LW_DT_SWAY] >= 0.98 * mc);
    CHECK("combined process: the formula is within 7 % above the Monte Carlo",
          out.max[LW_DT_SWAY] <= 1.07 * mc);
    CHECK_CLOSE("significant value 4 sqrt(m0_1 + m0_lf)", out.sig[LW_DT_SWAY],
                4 * sqrt(var1 + varlf), 1e-12, 0);
    /* the significant value would have been the wrong answer: the expected maximum differs */
    CHECK("expected maximum is not the significant amplitude", out.max[LW_DT_SWAY] > 1.5 * 2 * sqrt(var1 + varlf));
}

static void test_pchip(void)
{
    const double x[5] = {5, 7, 8, 11, 14};
    double lin[5], step[5] = {0, 0, 1, 1, 1};
    for (int k = 0; k < 5; ++k)
        lin[k] = 3.0 - 0.25 * x[k];
    int exact = 1, bounded = 1;
    for (int k = 0; k < 4; ++k)
        for (int q = 0; q <= 10; ++q) {
            double t = q / 10.0, xq = x[k] + t * (x[k + 1] - x[k]);
            exact &= fabs(lw_dt_pchip_at(x, lin, 5, k, t) - (3.0 - 0.25 * xq)) < 1e-13;
            double v = lw_dt_pchip_at(x, step, 5, k, t);
            bounded &= v >= -1e-15 && v <= 1 + 1e-15;
        }
    CHECK("monotone cubic: linear data reproduced", exact);
    CHECK("monotone cubic: no overshoot of a step", bounded);
    CHECK_CLOSE("monotone cubic: node values", lw_dt_pchip_at(x, step, 5, 1, 1.0), 1.0, 0, 1e-15);
    CHECK_CLOSE("two nodes: linear", lw_dt_pchip_at(x, step + 1, 2, 0, 0.3), 0.3, 1e-14, 0);
    /* smooth data: closer than linear interpolation (y = 1/x) */
    double inv[5], worst_c = 0, worst_l = 0, inner_c = 0, inner_l = 0;
    for (int k = 0; k < 5; ++k)
        inv[k] = 1.0 / x[k];
    for (int k = 0; k < 4; ++k) {
        double xq = 0.5 * (x[k] + x[k + 1]);
        double ec = fabs(lw_dt_pchip_at(x, inv, 5, k, 0.5) * xq - 1);
        double el = fabs(0.5 * (inv[k] + inv[k + 1]) * xq - 1);
        worst_c = fmax(worst_c, ec), worst_l = fmax(worst_l, el);
        if (k == 1 || k == 2) /* interior intervals: both end slopes from two secants */
            inner_c = fmax(inner_c, ec), inner_l = fmax(inner_l, el);
    }
    printf("  1/x at the interval midpoints: monotone cubic %.2e (interior %.2e), linear %.2e "
           "(interior %.2e)\n", worst_c, inner_c, worst_l, inner_l);
    CHECK("monotone cubic beats linear on 1/x (interior intervals, 2x)", inner_c < 0.5 * inner_l);
    CHECK("monotone cubic no worse than linear on 1/x", worst_c <= worst_l);
}

static void test_line_gradients(void)
{
    lw_terminal_params p;
    lw_terminal_params_defaults(&p);
    lw_dt_loads l;
    lw_error err;
    CHECK("loads model", lw_dt_loads_create(&l, &p, &err) == 0);
    lw_terminal_mooring m;
    CHECK("mooring", lw_terminal_mooring_create(&m, &p.ship, &p.mooring, &err) == 0);
    const double h[3] = {1e-3, 1e-3, 1e-6};
    for (int i = 0; i < m.n_lines; ++i)
        for (int j = 0; j < 3; ++j) {
            double T[2];
            for (int s = 0; s < 2; ++s) {
                double q[3] = {0, 0, 0};
                q[j] = s ? h[j] : -h[j];
                double c = cos(q[2]), sn = sin(q[2]);
                double rx = c * m.fairlead[i][0] - sn * m.fairlead[i][1];
                double ry = sn * m.fairlead[i][0] + c * m.fairlead[i][1];
                double d[3] = {m.bollard[i][0] - (q[0] + rx), m.bollard[i][1] - (q[1] + ry),
                               m.bollard[i][2] - m.fairlead[i][2]};
                double k;
                lw_terminal_line_tension(&m, i, sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), &T[s],
                                         &k, &err);
            }
            double fd = (T[1] - T[0]) / (2 * h[j]);
            CHECK_CLOSE("dT/dq of a line against a central difference", l.line_grad[i][j], fd, 1e-5,
                        1e-6 * l.line_t0[i] / h[j] * 1e-6);
        }
    CHECK_CLOSE("fender preload = lines' pull / fenders", l.fender_p0, m.fender_preload, 1e-14, 0);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

static void expect_refusal(const char *what, const char *text, const char *needle)
{
    lw_climate c;
    lw_error err;
    lw_error_clear(&err);
    int st = lw_climate_parse(&c, text, strlen(text), "t.csv", &err);
    CHECK(what, st < 0 && strstr(err.message, needle) != NULL);
    if (!(st < 0 && strstr(err.message, needle)))
        printf("  got %d '%s', wanted '%s'\n", st, err.message, needle);
}

static void test_climate_reader(void)
{
    lw_climate c;
    lw_error err;
    const char *good = "direction_deg,hs_m,extra,tp_s,probability\n-90,1.0,x,8,0.25\n\n-45,2.0,y,10,0.75\n";
    CHECK("good table", lw_climate_parse(&c, good, strlen(good), "g.csv", &err) == 0 && c.n_rows == 2);
    CHECK("columns in any order", c.rows[1].hs == 2.0 && c.rows[1].tp == 10 &&
                                      c.rows[1].direction_deg == -45 && c.rows[1].line == 4);
    lw_climate_free(&c);
    const char *commented = "# a comment\n# another\nhs_m,tp_s,direction_deg,probability\n1,8,-90,1\n1,8,-90x,0\n";
    lw_climate_parse(&c, commented, strlen(commented), "c.csv", &err);
    CHECK("comment lines before the header keep the line numbers", strstr(err.message, "c.csv:5:5:") != NULL);
    const char *hours = "hs_m,tp_s,direction_deg,occurrence_hours\n1,8,-90,100\n2,9,-90,300\n";
    CHECK("hours table", lw_climate_parse(&c, hours, strlen(hours), "h.csv", &err) == 0);
    CHECK_CLOSE("hours normalised", c.rows[1].probability, 0.75, 1e-15, 0);
    lw_climate_free(&c);
    expect_refusal("probabilities not summing to 1", "hs_m,tp_s,direction_deg,probability\n1,8,-90,0.5\n1,9,-90,0.4999\n",
                   "t.csv:3: the probabilities of the 2 rows sum to 0.9999");
    const char *within = "hs_m,tp_s,direction_deg,probability\n1,8,-90,0.5\n1,9,-90,0.5000005\n";
    CHECK("sum within 1e-6 accepted", lw_climate_parse(&c, within, strlen(within), "w.csv", &err) == 0);
    lw_climate_free(&c);
    expect_refusal("negative probability", "hs_m,tp_s,direction_deg,probability\n1,8,-90,-0.1\n", "t.csv:2:9: probability = -0.1");
    expect_refusal("negative hours", "hs_m,tp_s,direction_deg,occurrence_hours\n1,8,-90,-3\n", "t.csv:2:9: occurrence_hours = -3");
    expect_refusal("negative H_s", "hs_m,tp_s,direction_deg,probability\n-1,8,-90,1\n", "t.csv:2:1: hs_m = -1");
    expect_refusal("direction outside [-180, 180]", "hs_m,tp_s,direction_deg,probability\n1,8,190,1\n",
                   "t.csv:2:5: direction_deg = 190");
    expect_refusal("not a number", "hs_m,tp_s,direction_deg,probability\n1,8x,-90,1\n", "t.csv:2:3: tp_s '8x' is not a number");
    expect_refusal("missing field", "hs_m,tp_s,direction_deg,probability\n1,8,,1\n", "t.csv:2: column direction_deg is missing");
    expect_refusal("no header", "1,8,-90,1\n", "t.csv:1: not a wave-climate table");
    expect_refusal("both weights", "hs_m,tp_s,direction_deg,probability,occurrence_hours\n1,8,-90,1,3\n", "not both");
    expect_refusal("no rows", "hs_m,tp_s,direction_deg,probability\n", "no data rows");
    expect_refusal("zero hours", "hs_m,tp_s,direction_deg,occurrence_hours\n1,8,-90,0\n", "sum to 0");
    /* through the bounded file reader */
    write_file("climate_test.csv", good);
    CHECK("read from a file", lw_climate_read(&c, "climate_test.csv", &err) == 0 && c.n_rows == 2);
    lw_climate_free(&c);
    remove("climate_test.csv");
    CHECK("a folder is refused", lw_climate_read(&c, ".", &err) == LW_EIO);
}

static void test_pianc_table(void)
{
    /* the program's embedded table is the data file as it is in the repository */
    char *text = NULL;
    size_t n = 0;
    lw_error err;
    int st = lw_input_read(LW_SOURCE_ROOT "/data/pianc_1995_motion_criteria.csv", 1 << 20, "data",
                           &text, &n, &err);
    CHECK("data file read", st == 0);
    if (st == 0)
        CHECK("embedded table = data/pianc_1995_motion_criteria.csv",
              strlen(lw_pianc_1995_table) == n && memcmp(text, lw_pianc_1995_table, n) == 0);
    lw_free(text);
    lw_motion_criteria mc;
    CHECK("gas carrier row", lw_motion_criteria_from_table(lw_pianc_1995_table, "pianc", "gas_carrier", &mc, &err) == 0);
    /* PIANC (1995) Table 4.1, gas carriers with loading arms: surge 2.0 m, sway 2.0 m, yaw,
     * pitch, roll 2 deg, no heave limit; peak-to-peak except sway (zero-to-peak) */
    CHECK("gas carrier limits", mc.has[LW_DT_SURGE] && mc.limit[LW_DT_SURGE] == 2.0 &&
                                    mc.peak_to_peak[LW_DT_SURGE] && mc.limit[LW_DT_SWAY] == 2.0 &&
                                    !mc.peak_to_peak[LW_DT_SWAY] && !mc.has[LW_DT_HEAVE] &&
                                    mc.limit[LW_DT_YAW] == 2.0 && mc.limit[LW_DT_ROLL] == 2.0 &&
                                    mc.limit[LW_DT_PITCH] == 2.0);
    CHECK("unknown ship type refused, naming the types",
          lw_motion_criteria_from_table(lw_pianc_1995_table, "pianc", "submarine", &mc, &err) ==
                  LW_EINVAL && strstr(err.message, "gas_carrier"));
}

/* a one-row climate equals the terminal's own statistics for that sea state */

/* a load's statistics from the covariances against a direct quadrature written here: random
 * complex transfer vectors x_j of (surge, sway, yaw) per bin, the covariances assembled as
 * sum_j Re(x_a conj(x_b)) / 2, and the variance of g . X as sum_j |g . x_j|^2 / 2 (the load's
 * own transfer function); a single-motion row reduces to |g_j| sigma_j exactly; the bound
 * sum_j |g_j| sigma_j (Cauchy-Schwarz) is never below it */
static void test_load_statistics(void)
{
    enum { NB = 40 };
    double complex x1[NB][3], xl[NB][3];
    double om1[NB], oml[NB];
    for (int j = 0; j < NB; ++j) {
        om1[j] = 0.3 + 0.02 * j;
        oml[j] = 0.01 + 0.002 * j;
        for (int a = 0; a < 3; ++a) {
            double sc = a == 2 ? 0.01 : 1.0; /* yaw in rad */
            x1[j][a] = sc * (gaussian() + I * gaussian()) * 0.1;
            xl[j][a] = sc * (gaussian() + I * gaussian()) * 0.2;
        }
    }
    /* the terminal's moments: diagonal in m^2 and deg^2, cross terms in SI */
    lw_terminal_moments m;
    memset(&m, 0, sizeof m);
    static const int mode[3] = {0, 1, 5};
    static const int pa[3] = {0, 0, 1}, pb[3] = {1, 2, 2};
    const double deg = 180.0 / M_PI;
    for (int j = 0; j < NB; ++j) {
        for (int a = 0; a < 3; ++a) {
            double sc = a == 2 ? deg * deg : 1.0;
            double v1 = 0.5 * creal(x1[j][a] * conj(x1[j][a])) * sc;
            double vl = 0.5 * creal(xl[j][a] * conj(xl[j][a])) * sc;
            m.var1[mode[a]] += v1;
            m.m2_1[mode[a]] += v1 * om1[j] * om1[j];
            m.varlf[mode[a]] += vl;
            m.m2lf[mode[a]] += vl * oml[j] * oml[j];
        }
        for (int c = 0; c < 3; ++c) {
            double v1 = 0.5 * creal(x1[j][pa[c]] * conj(x1[j][pb[c]]));
            double vl = 0.5 * creal(xl[j][pa[c]] * conj(xl[j][pb[c]]));
            m.cross1[c] += v1;
            m.cross2_1[c] += v1 * om1[j] * om1[j];
            m.crosslf[c] += vl;
            m.cross2lf[c] += vl * oml[j] * oml[j];
        }
    }
    lw_dt_response r;
    memset(&r, 0, sizeof r);
    lw_dt_response_covariances(&r, &m);
    for (int d = 0; d < 6; ++d) {
        r.var1[d] = m.var1[d];
        r.varlf[d] = m.varlf[d];
        r.tz1[d] = m.var1[d] > 0 ? 2 * M_PI * sqrt(m.var1[d] / m.m2_1[d]) : 0;
        r.tzlf[d] = m.varlf[d] > 0 ? 2 * M_PI * sqrt(m.varlf[d] / m.m2lf[d]) : 0;
    }
    const double g[3] = {-3.1e5, 2.2e5, 4.0e7}; /* N/m, N/m, N/rad */
    double v = 0, m2 = 0;
    for (int j = 0; j < NB; ++j) {
        double complex l1 = 0, ll = 0;
        for (int a = 0; a < 3; ++a) {
            l1 += g[a] * x1[j][a];
            ll += g[a] * xl[j][a];
        }
        v += 0.5 * creal(l1 * conj(l1)) + 0.5 * creal(ll * conj(ll));
        m2 += 0.5 * creal(l1 * conj(l1)) * om1[j] * om1[j] + 0.5 * creal(ll * conj(ll)) * oml[j] * oml[j];
    }
    double sd, tz;
    lw_dt_load_statistics(&r, g, &sd, &tz);
    CHECK_CLOSE("load sigma = sqrt(sum |g . x_j|^2 / 2) of its own transfer function", sd, sqrt(v), 1e-12, 0);
    CHECK_CLOSE("load T_z = 2 pi sqrt(m0 / m2) of its own transfer function", tz, 2 * M_PI * sqrt(v / m2), 1e-12, 0);
    /* one line with this row: lw_dt_evaluate's sigma and expected maximum (its own N) */
    lw_downtime_params dp;
    lw_downtime_params_defaults(&dp);
    lw_dt_loads loads;
    memset(&loads, 0, sizeof loads);
    loads.n_lines = 3;
    loads.tail_mbl = 1e7;
    loads.line_t0[0] = 2e5;
    memcpy(loads.line_grad[0], g, sizeof g);
    /* single motions: sway alone, yaw alone (its variance in deg^2: the conversion) */
    loads.line_grad[1][1] = g[1];
    loads.line_grad[2][2] = g[2];
    loads.n_fenders = 1;
    loads.fender_p0 = 1e5;
    loads.fender_grad[0][1] = -2e6;
    loads.fender_grad[0][2] = -2e6 * 30.0;
    lw_dt_criteria crit;
    lw_dt_criteria_init(&crit, &dp, &loads);
    const double D = 3 * 3600.0;
    lw_dt_row_result out, bound;
    lw_dt_evaluate(&crit, &loads, D, &r, &out);
    CHECK("response statistics, not the bound", out.loads_bound == 0);
    CHECK_CLOSE("line sigma in the row = the direct quadrature", out.line_sigma[0], sqrt(v), 1e-12, 0);
    CHECK_CLOSE("sway alone: |dT/dsway| sigma_sway", out.line_sigma[1],
                fabs(g[1]) * sqrt(m.var1[1] + m.varlf[1]), 1e-13, 0);
    CHECK_CLOSE("yaw alone: |dT/dyaw| sigma_yaw (deg -> rad)", out.line_sigma[2],
                fabs(g[2]) * sqrt(m.var1[5] + m.varlf[5]) / deg, 1e-13, 0);
    double tmax0 = loads.line_t0[0] + sqrt(v) * lw_dt_expected_max_factor(D / tz);
    CHECK("largest line identified", out.tension_max >= tmax0 * (1 - 1e-12));
    /* the fender: F = P - k_f (sway + x_f yaw), contact loss Phi(-P / sigma_F) with the new sigma */
    double vf = 0;
    for (int j = 0; j < NB; ++j) {
        double complex f1 = loads.fender_grad[0][1] * x1[j][1] + loads.fender_grad[0][2] * x1[j][2];
        double complex fl = loads.fender_grad[0][1] * xl[j][1] + loads.fender_grad[0][2] * xl[j][2];
        vf += 0.5 * creal(f1 * conj(f1)) + 0.5 * creal(fl * conj(fl));
    }
    CHECK_CLOSE("fender sigma = the direct quadrature", out.fender_sigma[0], sqrt(vf), 1e-12, 0);
    CHECK_CLOSE("contact loss Phi(-P / sigma_F) with the new sigma", out.contact_loss,
                0.5 * erfc(loads.fender_p0 / sqrt(vf) / sqrt(2.0)), 1e-12, 0);
    /* the same row without covariances: the bound, never below */
    lw_dt_response rb = r;
    rb.has_cov = 0;
    lw_dt_evaluate(&crit, &loads, D, &rb, &bound);
    CHECK("no covariances: the bound is used", bound.loads_bound == 1);
    for (int i = 0; i < 3; ++i)
        CHECK("bound >= response sigma (Cauchy-Schwarz)", bound.line_sigma[i] >= out.line_sigma[i] * (1 - 1e-12));
    CHECK("bound >= response sigma, fender", bound.fender_sigma[0] >= out.fender_sigma[0] * (1 - 1e-12));
    CHECK_CLOSE("single motion: the bound is exact", bound.line_sigma[1], out.line_sigma[1], 1e-13, 0);
    CHECK("three motions, random phases: the bound is strict", bound.line_sigma[0] > 1.01 * out.line_sigma[0]);
}


/* the bound sum_j |dT/dq_j| sigma_j from a row's own motion significant values (the test's
 * assembly): every line and fender of every row of r must be at or below it */
static void check_bound_every_row(const char *what, const lw_downtime_result *r)
{
    int bad = 0, n = 0;
    const double rad = M_PI / 180.0;
    for (size_t k = 0; k < (size_t)r->n_layouts * r->n_rows; ++k) {
        const lw_dt_row_result *o = &r->rows[k];
        double sq[3] = {o->sig[LW_DT_SURGE] / 4, o->sig[LW_DT_SWAY] / 4, o->sig[LW_DT_YAW] / 4 * rad};
        for (int i = 0; i < r->loads.n_lines + r->loads.n_fenders; ++i) {
            const double *g = i < r->loads.n_lines ? r->loads.line_grad[i]
                                                   : r->loads.fender_grad[i - r->loads.n_lines];
            double s = i < r->loads.n_lines ? o->line_sigma[i]
                                                                  : o->fender_sigma[i - r->loads.n_lines];
            double b = fabs(g[0]) * sq[0] + fabs(g[1]) * sq[1] + fabs(g[2]) * sq[2];
            bad += !(s >= 0 && s <= b * (1 + 1e-9));
            n++;
        }
    }
    char msg[160];
    snprintf(msg, sizeof msg, "%s: every load's sigma <= sum |dT/dq_j| sigma_j (%d loads x rows, %d not)", what, n, bad);
    CHECK(msg, bad == 0 && n > 0);
}

/* The first-order covariances of the horizontal motions (lw_terminal_moments.cross1 and
 * cross2_1) against the test's own sums over the transfer set's complex motions per bin
 * (lw_terminal_transfer_motions): C_ab = sum_e w_e sum_j Re(x_a conj(x_b)) / 2 over the nodes
 * e the row interpolates between, and with omega_j^2 (omega_j = 2 pi (f_lo + (j + 1/2) df),
 * the grid's bin centres) for the second moments; to 1e-9 of sqrt(C_aa C_bb).  The pairs
 * are named here by their modes (surge 0, sway 1, yaw 5) and read from the documented
 * fields, so a swapped pair or a sign error in the terminal's cross terms shows.  The auto
 * terms from the same motions must equal var1 (deg^2 for yaw): the motions are those the
 * variances use. */
static void check_first_order_covariances(const char *what, const lw_terminal_tf *tf,
                                          const double *amp, int first, int last, double hs,
                                          double tp, int n, double f_lo, double df,
                                          const lw_terminal_moments *mo)
{
    lw_error err;
    double w[2];
    double complex *x = lw_malloc((size_t)2 * n * 6 * sizeof *x);
    int ok = x && lw_terminal_transfer_motions(tf, amp, first, last, hs, tp, w, x, &err) == 0;
    CHECK("first-order motions of the row", ok);
    if (!ok) {
        lw_free(x);
        return;
    }
    double C[6][6] = {{0}}, C2[6][6] = {{0}};
    for (int e = 0; e < 2; ++e)
        for (int j = 0; j < n; ++j) {
            double om = 2.0 * M_PI * (f_lo + (j + 0.5) * df);
            const double complex *xj = x + ((size_t)e * n + j) * 6;
            for (int a = 0; a < 6; ++a)
                for (int b = 0; b < 6; ++b) {
                    double v = w[e] * 0.5 * creal(xj[a] * conj(xj[b]));
                    C[a][b] += v;
                    C2[a][b] += v * om * om;
                }
        }
    const double deg = 180.0 / M_PI;
    char msg[160];
    for (int d = 0; d < 6; ++d) {
        double sc = d >= 3 ? deg * deg : 1.0;
        snprintf(msg, sizeof msg, "%s: var1[%d] = sum Re(x conj x)/2 of the motions", what, d);
        CHECK_CLOSE(msg, mo->var1[d], C[d][d] * sc, 1e-9, 0);
    }
    static const struct { int a, b; const char *name; } pair[3] = {
        {0, 1, "surge-sway"}, {0, 5, "surge-yaw"}, {1, 5, "sway-yaw"}};
    const double got[3] = {mo->cross1[0], mo->cross1[1], mo->cross1[2]};
    const double got2[3] = {mo->cross2_1[0], mo->cross2_1[1], mo->cross2_1[2]};
    for (int c = 0; c < 3; ++c) {
        int a = pair[c].a, b = pair[c].b;
        snprintf(msg, sizeof msg, "%s: first-order covariance %s = sum Re(x_a conj x_b)/2", what,
                 pair[c].name);
        CHECK_CLOSE(msg, got[c], C[a][b], 0, 1e-9 * sqrt(C[a][a] * C[b][b]));
        snprintf(msg, sizeof msg, "%s: its second moment %s (omega^2)", what, pair[c].name);
        CHECK_CLOSE(msg, got2[c], C2[a][b], 0, 1e-9 * sqrt(C2[a][a] * C2[b][b]));
        printf("  %s: %s correlation %.4f (first order)\n", what, pair[c].name,
               C[a][b] / sqrt(C[a][a] * C[b][b]));
    }
    lw_free(x);
}

/* One layout (L_b 800 m, crest R_c, one shore) on a coarse 12-frequency hull table, the
 * PIANC gas-carrier criteria: the set-up of the tests against direct terminal runs. */
static void one_layout_params(lw_terminal_params *p, lw_downtime_params *dp, double crest,
                              int threads)
{
    lw_terminal_params_defaults(p);
    p->n_hydro_frequencies = 12;
    p->hydro_f_min = 0.02;
    p->hydro_f_max = 0.24;
    p->n_lengths = 1, p->lengths[0] = 800;
    p->n_crests = 1, p->crests[0] = crest;
    p->n_shores = 1;
    p->threads = threads;
    lw_downtime_params_defaults(dp);
    lw_motion_criteria_from_table(lw_pianc_1995_table, "pianc", "gas_carrier", &dp->motions, NULL);
}

static void test_one_row_equals_terminal(void)
{
    lw_terminal_params p;
    lw_downtime_params dp;
    one_layout_params(&p, &dp, 2, 1);
    dp.reference_hs = 2.5;
    lw_error err;
    const char *one = "hs_m,tp_s,direction_deg,probability\n2.5,13,-45,1\n";
    lw_climate cl;
    CHECK("climate", lw_climate_parse(&cl, one, strlen(one), "one.csv", &err) == 0);
    lw_downtime_result *r = NULL;
    int st = lw_downtime_run(&p, &dp, &cl, &r, &err);
    CHECK("downtime run", st == 0);
    if (st < 0) {
        printf("  %s\n", err.message);
        lw_climate_free(&cl);
        return;
    }
    /* the terminal's own row: seed angle 45 deg = plan-view direction -45 deg */
    lw_terminal_hull *hull = NULL;
    lw_terminal_mooring moor;
    double K[3][3];
    lw_terminal_row row;
    CHECK("terminal", lw_terminal_hull_create(&hull, &p, &err) == 0 &&
                          lw_terminal_mooring_create(&moor, &p.ship, &p.mooring, &err) == 0 &&
                          lw_terminal_mooring_stiffness(&moor, K, &err) == 0 &&
                          lw_terminal_layout(&p, hull, (const double (*)[3])K, 800, 2, &p.shores[0],
                                             45.0, &row, NULL, &err) == 0);
    const lw_dt_row_result *o = &r->rows[0];
    CHECK_CLOSE("surge 4 sqrt(m0)", o->sig[LW_DT_SURGE], row.surge_sig, 1e-9, 0);
    CHECK_CLOSE("sway 4 sqrt(m0)", o->sig[LW_DT_SWAY], row.sway_sig, 1e-9, 0);
    CHECK_CLOSE("heave 4 sqrt(m0)", o->sig[LW_DT_HEAVE], row.heave_sig, 1e-9, 0);
    CHECK_CLOSE("roll 4 sqrt(m0)", o->sig[LW_DT_ROLL], row.roll_sig_deg, 1e-9, 0);
    CHECK_CLOSE("pitch 4 sqrt(m0)", o->sig[LW_DT_PITCH], row.pitch_sig_deg, 1e-9, 0);
    CHECK_CLOSE("yaw 4 sqrt(m0)", o->sig[LW_DT_YAW], row.yaw_sig_deg, 1e-9, 0);
    CHECK("one exact node", r->n_nodes == 1 && r->nodes_exact && r->terminal_runs == 1);
    /* the line tensions' sigma against the test's own assembly from the terminal's transfer
     * set on the run's grid (its motion variances and the horizontal motions' covariances) and
     * dT/dq: sigma_i^2 = sum_ab g_ia g_ib C_ab */
    {
        lw_terminal_group *g = NULL;
        lw_terminal_tf *tf = NULL;
        double hs_node = 2.5, tp_node = 13;
        int ok = r->scheme == LW_DT_SCHEME_TRANSFER &&
                 lw_terminal_group_create(&p, hull, 800, 2, 45.0, r->grid_n, r->grid_f_lo,
                                          r->grid_df, &g, &err) == 0 &&
                 lw_terminal_transfer_create(g, (const double (*)[3])K, 2, &p.shores[0], 1,
                                             &hs_node, &tp_node, &tf, &err) == 0;
        CHECK("transfer set of the one-row layout", ok);
        double amp[LW_DT_MAX_GRID];
        int first = 0, last = 0;
        lw_sea_state sea = p.sea;
        sea.hs = 2.5;
        sea.tp = 13;
        lw_terminal_moments mo;
        memset(&mo, 0, sizeof mo);
        ok = ok && lw_terminal_grid_amplitudes(&sea, r->grid_n, r->grid_f_lo, r->grid_df, amp,
                                               &first, &last, &err) == 0 &&
             lw_terminal_transfer_eval(tf, amp, first, last, 2.5, 13, &mo, &err) == 0;
        CHECK("moments of the row", ok);
        if (ok)
            check_first_order_covariances("one row", tf, amp, first, last, 2.5, 13, r->grid_n,
                                          r->grid_f_lo, r->grid_df, &mo);
        const double rad = M_PI / 180.0;
        double C[3][3] = {{mo.var1[0] + mo.varlf[0], mo.cross1[0] + mo.crosslf[0], mo.cross1[1] + mo.crosslf[1]},
                          {0, mo.var1[1] + mo.varlf[1], mo.cross1[2] + mo.crosslf[2]},
                          {0, 0, (mo.var1[5] + mo.varlf[5]) * rad * rad}};
        C[1][0] = C[0][1], C[2][0] = C[0][2], C[2][1] = C[1][2];
        /* covariances are bounded by the variances (Cauchy-Schwarz, per part) */
        CHECK("first-order covariances within sqrt(var_a var_b)",
              fabs(mo.cross1[0]) <= sqrt(mo.var1[0] * mo.var1[1]) &&
              fabs(mo.cross1[1]) <= sqrt(mo.var1[0] * mo.var1[5]) * rad &&
              fabs(mo.cross1[2]) <= sqrt(mo.var1[1] * mo.var1[5]) * rad);
        CHECK("low-frequency covariances within sqrt(var_a var_b)",
              fabs(mo.crosslf[0]) <= sqrt(mo.varlf[0] * mo.varlf[1]) &&
              fabs(mo.crosslf[1]) <= sqrt(mo.varlf[0] * mo.varlf[5]) * rad &&
              fabs(mo.crosslf[2]) <= sqrt(mo.varlf[1] * mo.varlf[5]) * rad);
        /* the sway-yaw correlation of a quartering sea is not negligible: the statistic
         * differs from the bound here */
        printf("  one row: correlations surge-sway %.3f, surge-yaw %.3f, sway-yaw %.3f (total)\n",
               C[0][1] / sqrt(C[0][0] * C[1][1]), C[0][2] / sqrt(C[0][0] * C[2][2]),
               C[1][2] / sqrt(C[1][1] * C[2][2]));
        double worst = 0;
        for (int i = 0; ok && i < r->loads.n_lines; ++i) {
            const double *gi = r->loads.line_grad[i];
            double v = 0;
            for (int a2 = 0; a2 < 3; ++a2)
                for (int b2 = 0; b2 < 3; ++b2)
                    v += gi[a2] * gi[b2] * C[a2][b2];
            char what[96];
            snprintf(what, sizeof what, "line %d: sigma = sqrt(g^T C g) of the terminal's moments", i);
            CHECK_CLOSE(what, o->line_sigma[i], sqrt(v), 1e-9, 0);
            double b = fabs(gi[0]) * sqrt(C[0][0]) + fabs(gi[1]) * sqrt(C[1][1]) + fabs(gi[2]) * sqrt(C[2][2]);
            worst = fmax(worst, sqrt(v) / b);
        }
        printf("  one row: line sigma / bound, largest %.3f\n", worst);
        CHECK("one row: the response statistics, not the bound", o->loads_bound == 0);
        lw_terminal_transfer_free(&tf);
        lw_terminal_group_free(&g);
    }
    check_bound_every_row("one row", r);
    CHECK_CLOSE("downtime = 100 x [any exceeded]", r->layouts[0].downtime_pct, o->exceeded ? 100.0 : 0.0, 0, 1e-12);
    /* the expected maximum of surge from the terminal's significant value: peak-to-peak,
     * 2 sqrt(m0) factor(N) >= 2 x (H_s/4) sqrt(2 ln N) */
    CHECK("surge maximum above twice the significant amplitude", o->max[LW_DT_SURGE] > row.surge_sig);
    /* a direction the terminal cannot take is refused with the row's line */
    const char *off = "hs_m,tp_s,direction_deg,probability\n2.5,13,-45,0.5\n1,8,30,0.5\n";
    lw_climate c2;
    lw_climate_parse(&c2, off, strlen(off), "off.csv", &err);
    lw_downtime_result *r2 = NULL;
    CHECK("offshore-going row refused at its line",
          lw_downtime_run(&p, &dp, &c2, &r2, &err) == LW_EINVAL && strstr(err.message, "off.csv:3:") && !r2);
    lw_climate_free(&c2);
    /* wave-height nodes: with hs_nodes 2 the rows at H_s = 1 and 3 m are nodes themselves and
     * equal the terminal's own runs at those heights (K_t, K_r, roll damping of each) */
    const char *two = "hs_m,tp_s,direction_deg,probability\n1.0,13,-45,0.5\n3.0,13,-45,0.5\n";
    lw_climate c3;
    CHECK("two-row climate", lw_climate_parse(&c3, two, strlen(two), "two.csv", &err) == 0);
    dp.hs_nodes = 2;
    lw_downtime_result *r3 = NULL;
    CHECK("downtime run with H_s nodes", lw_downtime_run(&p, &dp, &c3, &r3, &err) == 0);
    /* one set of transfer functions (one layout x direction) holds both H_s nodes */
    CHECK("two exact H_s nodes", r3 && r3->n_hs_nodes == 2 && r3->hs_nodes_exact &&
                                     r3->scheme == LW_DT_SCHEME_TRANSFER && r3->terminal_runs == 1);
    for (int k = 0; r3 && k < 2; ++k) {
        lw_terminal_params q = p;
        q.sea.hs = k ? 3.0 : 1.0;
        lw_terminal_row direct;
        lw_terminal_layout(&q, hull, (const double (*)[3])K, 800, 2, &p.shores[0], 45.0, &direct, NULL, &err);
        CHECK_CLOSE("H_s node: sway 4 sqrt(m0) = the terminal's", r3->rows[k].sig[LW_DT_SWAY], direct.sway_sig, 1e-9, 0);
        CHECK_CLOSE("H_s node: roll 4 sqrt(m0) = the terminal's", r3->rows[k].sig[LW_DT_ROLL], direct.roll_sig_deg, 1e-9, 0);
        CHECK_CLOSE("H_s node: yaw 4 sqrt(m0) = the terminal's", r3->rows[k].sig[LW_DT_YAW], direct.yaw_sig_deg, 1e-9, 0);
    }
    if (r3)
        check_bound_every_row("two H_s nodes", r3);
    lw_downtime_result_free(&r3);
    lw_climate_free(&c3);
    /* the open sea (L_b 0: the incident wave and its coast image, analytic parts) at a node */
    {
        lw_terminal_params q = p;
        q.lengths[0] = 0;
        lw_downtime_result *r4 = NULL;
        lw_terminal_row direct;
        CHECK("open-sea downtime run", lw_downtime_run(&q, &dp, &cl, &r4, &err) == 0 &&
                  lw_terminal_layout(&q, hull, (const double (*)[3])K, 0, 2, &p.shores[0], 45.0,
                                     &direct, NULL, &err) == 0);
        if (r4) {
            CHECK_CLOSE("open sea: surge 4 sqrt(m0) = the terminal's", r4->rows[0].sig[LW_DT_SURGE], direct.surge_sig, 1e-9, 0);
            CHECK_CLOSE("open sea: sway 4 sqrt(m0) = the terminal's", r4->rows[0].sig[LW_DT_SWAY], direct.sway_sig, 1e-9, 0);
            CHECK_CLOSE("open sea: roll 4 sqrt(m0) = the terminal's", r4->rows[0].sig[LW_DT_ROLL], direct.roll_sig_deg, 1e-9, 0);
            CHECK_CLOSE("open sea: yaw 4 sqrt(m0) = the terminal's", r4->rows[0].sig[LW_DT_YAW], direct.yaw_sig_deg, 1e-9, 0);
        }
        lw_downtime_result_free(&r4);
    }
    lw_terminal_hull_free(&hull);
    lw_downtime_result_free(&r);
    lw_climate_free(&cl);
}

/* rows between the H_s nodes and away from the nodes' T_p against direct terminal runs: the
 * transfer functions of one layout (L_b 800, R_c 1: K_t varies with H_s), nodes at H_s 1 and
 * 3.5 m on the table's ridge; the direct runs with 80 components (their own quadrature
 * converged to the grid's); tolerances from README.md "Downtime" (frozen across-ship
 * wavenumbers between nodes, the low-frequency heave's quadrature) */
static void test_rows_between_nodes(void)
{
    lw_terminal_params p;
    lw_downtime_params dp;
    one_layout_params(&p, &dp, 1, 2);
    dp.hs_nodes = 2;
    lw_error err;
    const char *text = "hs_m,tp_s,direction_deg,probability\n1.0,9,-45,0.3\n3.5,13,-45,0.3\n"
                       "1.8,11.5,-45,0.2\n2.6,10,-45,0.1\n3.0,12.5,-45,0.1\n";
    lw_climate cl;
    CHECK("climate", lw_climate_parse(&cl, text, strlen(text), "ridge.csv", &err) == 0);
    lw_downtime_result *r = NULL;
    int st = lw_downtime_run(&p, &dp, &cl, &r, &err);
    CHECK("downtime run", st == 0);
    if (st < 0) {
        printf("  %s\n", err.message);
        lw_climate_free(&cl);
        return;
    }
    CHECK("two H_s nodes, one transfer set", r->n_hs_nodes == 2 && r->terminal_runs == 1 &&
                                                 r->scheme == LW_DT_SCHEME_TRANSFER);
    lw_terminal_hull *hull = NULL;
    lw_terminal_mooring moor;
    double K[3][3];
    CHECK("terminal", lw_terminal_hull_create(&hull, &p, &err) == 0 &&
                          lw_terminal_mooring_create(&moor, &p.ship, &p.mooring, &err) == 0 &&
                          lw_terminal_mooring_stiffness(&moor, K, &err) == 0);
    /* relative tolerance per motion: surge, sway, heave, roll, pitch, yaw */
    const double tol[6] = {0.02, 0.02, 0.10, 0.06, 0.02, 0.02};
    static const char *const name[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    for (int i = 2; hull && i < cl.n_rows; ++i) {
        lw_terminal_params q = p;
        q.sea.hs = cl.rows[i].hs;
        q.sea.tp = cl.rows[i].tp;
        q.sea.n_frequencies = 80;
        lw_terminal_row w;
        CHECK("direct run", lw_terminal_layout(&q, hull, (const double (*)[3])K, 800, 1,
                                               &p.shores[0], 45.0, &w, NULL, &err) == 0);
        const double direct[6] = {w.surge_sig, w.sway_sig, w.heave_sig, w.roll_sig_deg,
                                  w.pitch_sig_deg, w.yaw_sig_deg};
        printf("  row H_s %.1f m, T_p %.1f s: 4 sqrt(m0) row / direct - 1:", q.sea.hs, q.sea.tp);
        for (int d = 0; d < 6; ++d)
            printf(" %s %+.4f", name[d], r->rows[i].sig[d] / direct[d] - 1.0);
        printf("\n");
        for (int d = 0; d < 6; ++d) {
            char what[96];
            snprintf(what, sizeof what, "off-node row %d: %s 4 sqrt(m0) = the direct run's", i, name[d]);
            CHECK_CLOSE(what, r->rows[i].sig[d], direct[d], tol[d], 0);
        }
    }
    check_bound_every_row("rows between the nodes", r);
    /* a row between two nodes (its covariances the weighted sum of both nodes'): the
     * first-order cross terms against the test's own sums over the motions */
    {
        lw_terminal_group *g = NULL;
        lw_terminal_tf *tf = NULL;
        const double node_hs[2] = {1.0, 3.5}, node_tp[2] = {9, 13};
        int ok = hull && lw_terminal_group_create(&p, hull, 800, 1, 45.0, r->grid_n, r->grid_f_lo,
                                                  r->grid_df, &g, &err) == 0 &&
                 lw_terminal_transfer_create(g, (const double (*)[3])K, 1, &p.shores[0], 2,
                                             node_hs, node_tp, &tf, &err) == 0;
        CHECK("two-node transfer set", ok);
        double amp[LW_DT_MAX_GRID], w[2] = {0, 0};
        int first = 0, last = 0;
        lw_sea_state sea = p.sea;
        sea.hs = 1.8;
        sea.tp = 11.5;
        lw_terminal_moments mo;
        double complex *x = lw_malloc((size_t)2 * r->grid_n * 6 * sizeof *x);
        ok = ok && x &&
             lw_terminal_grid_amplitudes(&sea, r->grid_n, r->grid_f_lo, r->grid_df, amp, &first,
                                         &last, &err) == 0 &&
             lw_terminal_transfer_eval(tf, amp, first, last, 1.8, 11.5, &mo, &err) == 0 &&
             lw_terminal_transfer_motions(tf, amp, first, last, 1.8, 11.5, w, x, &err) == 0;
        CHECK("moments of the row between the nodes", ok);
        printf("  row between the nodes: node weights %.4f %.4f\n", w[0], w[1]);
        CHECK("the row takes both nodes", w[0] > 0 && w[1] > 0 && fabs(w[0] + w[1] - 1) < 1e-12);
        if (ok)
            check_first_order_covariances("row between the nodes", tf, amp, first, last, 1.8,
                                          11.5, r->grid_n, r->grid_f_lo, r->grid_df, &mo);
        lw_free(x);
        lw_terminal_transfer_free(&tf);
        lw_terminal_group_free(&g);
    }
    lw_terminal_hull_free(&hull);
    lw_downtime_result_free(&r);
    lw_climate_free(&cl);
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice (the CLI's main makes it): threaded sweeps */
    test_rayleigh();
    test_pchip();
    test_line_gradients();
    test_climate_reader();
    test_pianc_table();
    test_expected_max_monte_carlo();
    test_load_statistics();
    test_one_row_equals_terminal();
    test_rows_between_nodes();
    return lw_test_finish("test_downtime");
}

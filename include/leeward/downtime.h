/* downtime.h: berth downtime of the moored ship behind the breakwater (issue 17): for every
 * layout of the terminal study (breakwater length x crest height x shore) and every row of
 * the site's wave climate (climate.h), the expected maximum motions in a stated duration
 * against the motion criteria (criteria.h), the line tensions and fender forces against
 * their working limits, and the downtime = sum of the probabilities of the rows in which any
 * criterion is exceeded.
 *
 * How the terminal's response enters ("transfer functions once per layout"): for a
 * long-crested climate (LW_DT_SCHEME_TRANSFER) the terminal stores per layout and climate
 * direction its transfer functions on one frequency grid (terminal.h, lw_terminal_tf: the
 * parts' first-order motion transfer, the roll column of the receptance, the pairs'
 * low-frequency responses at the H_s nodes), and a row costs a spectrum evaluation and
 * quadratures with its own K_t, K_r and roll-damping linearisation; exact at a node, the
 * measured error between nodes is in README.md, "Downtime".  The nodes: hs_nodes heights (the
 * table's own when it has no more distinct ones, else evenly spaced; 1: H_ref), each at the
 * probability-weighted mean T_p of the direction's rows nearest to it.
 * A directionally spread climate (LW_DT_SCHEME_NODES) runs the terminal model
 * (lw_terminal_layout) once per layout, direction, peak-period node and wave-height node; a
 * row's variances per H^2 (first order) and per H^4 (low frequency) are interpolated between
 * the nodes, monotone-cubic in T_p and linear in H_s (held at the end nodes outside them), and
 * multiplied by H_s^2 and H_s^4: exact at a node, an interpolation of K_t(R_c/H_s), K_r(H_s)
 * and the roll linearisation between them.
 *
 * Expected maximum (Davenport 1964, the Rice up-crossing form of Cartwright & Longuet-Higgins
 * 1956): a zero-mean Gaussian response of variance m0 crossing zero upward N = D / T_z times
 * in the duration D has the expected largest maximum
 *     E[max] = sqrt(m0) (sqrt(2 ln N) + gamma_E / sqrt(2 ln N)),  gamma_E = 0.5772...,
 * valid for broad-band (first-order + low-frequency) processes as it rests on up-crossings,
 * not on a narrow-band peak distribution.  The two parts are independent Gaussian processes,
 * so they add in variance, m0 = m0_1 + m0_lf, and in m2; T_z = 2 pi sqrt(m0/m2) (Rice 1944).
 * A peak-to-peak criterion is compared with 2 E[max] (a crest-to-trough excursion of the
 * symmetric process).  N < 2 is taken as 2. */
#ifndef LW_DOWNTIME_H
#define LW_DOWNTIME_H

#include "climate.h"
#include "criteria.h"
#include "lw_error.h"
#include "progress.h"
#include "terminal.h"

#define LW_DT_EULER_GAMMA 0.57721566490153286
#define LW_DT_MAX_NODES 16
#define LW_DT_MAX_DIRECTIONS 36 /* distinct climate directions */
#define LW_DT_MAX_CRITERIA (LW_DT_N_MOTIONS + 3) /* six motions, tail, wire, fender */

enum { LW_DT_CRIT_TAIL = LW_DT_N_MOTIONS, LW_DT_CRIT_WIRE, LW_DT_CRIT_FENDER };
/* criterion ids written in downtime.csv: surge .. yaw, line_tension_tail,
 * line_tension_wire, fender_reaction */
extern const char *const lw_dt_criterion_names[LW_DT_MAX_CRITERIA];

/* ---- statistics (pure functions) ---- */
/* P(A > x) of a Rayleigh amplitude A of a Gaussian process of variance m0. */
double lw_dt_rayleigh_exceedance(double x, double m0);
/* P(max of n independent Rayleigh amplitudes > x). */
double lw_dt_max_exceedance(double x, double m0, double n);
/* E[max] / sqrt(m0) for N zero up-crossings (see top of file). */
double lw_dt_expected_max_factor(double n_crossings);
/* Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980) of y over the
 * increasing nodes x[0..n) at x[k0] + t (x[k0+1] - x[k0]), t in [0, 1], k0 <= n - 2 (n = 1:
 * y[0]; n = 2: linear): no overshoot, so an interpolated variance stays >= 0.  The rows'
 * T_p interpolation between the nodes. */
double lw_dt_pchip_at(const double *x, const double *y, int n, int k0, double t);
/* Standard normal cumulative distribution. */
double lw_dt_normal_cdf(double z);

typedef struct lw_downtime_params {
    double duration_h;       /* D, h (3) */
    int has_target;
    double target_pct;       /* downtime target, % */
    double reference_hs;     /* H_ref, m (the case's sea_state.hs, else 2.5) */
    int tp_nodes;            /* peak-period nodes (4) */
    int hs_nodes;            /* wave-height nodes (1: H_ref alone) */
    /* climate spectrum (the terminal's sea-state discretisation otherwise) */
    int spectrum;            /* LW_WF_SPECTRUM_PM / _JONSWAP */
    double gamma;            /* JONSWAP */
    double s_max;            /* Goda's s_max, 0 = long-crested */
    int direction_bins;      /* direction components of a spread sea */
    lw_motion_criteria motions;
    double tail_mbl_fraction;   /* OCIMF MEG4: 0.50 for synthetic tails */
    double wire_mbl;            /* N; 0 = not given: no wire criterion */
    double wire_mbl_fraction;   /* OCIMF MEG4: 0.55 for steel wires */
    double fender_rated_reaction; /* N per fender; 0 = not given: no fender criterion */
    /* progress of the terminal runs (the CLI's lw_progress_tty); NULL: none */
    lw_progress_fn progress;
    void *progress_user;
} lw_downtime_params;

void lw_downtime_params_defaults(lw_downtime_params *p);
/* "downtime.KEY = value: must be RANGE" on the first bad value. */
int lw_downtime_params_validate(const lw_downtime_params *p, lw_error *err);

/* One sea state's response at the berth: variances of the first-order and low-frequency
 * parts of the six motions (m^2, deg^2) and their mean zero-crossing periods (s).  With
 * has_cov (the transfer functions), also the covariance matrices of q = (surge m, sway m,
 * yaw rad) of each part and their second moments (the same times omega^2): the line and
 * fender loads' statistics then follow from their own transfer functions (dT/dq . X), the
 * signs and phases between the motions included; without (the node scheme) the loads use the
 * bound sigma <= sum_j |dT/dq_j| sigma_j. */
typedef struct lw_dt_response {
    double var1[LW_DT_N_MOTIONS], varlf[LW_DT_N_MOTIONS];
    double tz1[LW_DT_N_MOTIONS], tzlf[LW_DT_N_MOTIONS];
    int has_cov;
    double cov1[3][3], cov2_1[3][3], covlf[3][3], cov2lf[3][3];
} lw_dt_response;
/* The response's covariances from the terminal's moments (diagonal from var1 .. m2lf with yaw
 * in rad, off-diagonal from cross1 .. cross2lf), has_cov set. */
void lw_dt_response_covariances(lw_dt_response *r, const lw_terminal_moments *m);
/* A load's standard deviation and mean zero-crossing period (s; 0 without energy) for the
 * row of sensitivities g (per surge m, sway m, yaw rad), from the covariances:
 * var = g^T (C_1 + C_lf) g, m2 = g^T (C2_1 + C2_lf) g, T_z = 2 pi sqrt(var / m2). */
void lw_dt_load_statistics(const lw_dt_response *r, const double g[3], double *sd, double *tz);

/* The mooring's load model, linear about the working point (terminal_mooring.c): per line
 * the pretension and dT/dq (q = surge m, sway m, yaw rad); per fender the preload and
 * dF/dq with the fender's own stiffness (in contact). */
typedef struct lw_dt_loads {
    int n_lines, n_fenders;
    double line_t0[LW_TERMINAL_N_LINES], line_grad[LW_TERMINAL_N_LINES][3];
    double fender_p0, fender_grad[8][3];
    double tail_mbl;
} lw_dt_loads;
int lw_dt_loads_create(lw_dt_loads *l, const lw_terminal_params *tp, lw_error *err);

/* Everything a climate row gives, per layout. */
typedef struct lw_dt_row_result {
    double sig[LW_DT_N_MOTIONS];   /* 4 sqrt(m0), first order + low frequency */
    double max[LW_DT_N_MOTIONS];   /* expected maximum in D in the criterion's definition
                                      (peak-to-peak or amplitude; peak-to-peak without one) */
    double ratio[LW_DT_MAX_CRITERIA]; /* expected maximum / limit (NaN: criterion not used) */
    double tension_max, tension_sig; /* N: largest line's expected maximum, its T0 + 2 sigma */
    double fender_max, fender_sig;   /* N: largest fender's */
    double contact_loss;             /* largest P(fender force < 0) */
    double line_sigma[LW_TERMINAL_N_LINES], fender_sigma[8]; /* N: each load's standard deviation */
    double tension_sd, fender_sd;    /* N: those of the largest line and fender above */
    int loads_bound;                 /* 1: the loads' sigma is the bound sum_j |dT/dq_j| sigma_j
                                        (node scheme: no covariances), 0: response statistics */
    int governing;                   /* criterion of the largest ratio (-1: none) */
    int exceeded;                    /* any ratio > 1 */
} lw_dt_row_result;

/* The criteria and limits in use: limit[c] (NaN: not used), units, descriptions. */
typedef struct lw_dt_criteria {
    int used[LW_DT_MAX_CRITERIA];
    int peak_to_peak[LW_DT_MAX_CRITERIA]; /* motions: compared as peak-to-peak (2 E[max]) */
    double limit[LW_DT_MAX_CRITERIA];
    char unit[LW_DT_MAX_CRITERIA][8];
    char quantity[LW_DT_MAX_CRITERIA][96];
    char source[LW_DT_MAX_CRITERIA][192];
} lw_dt_criteria;
void lw_dt_criteria_init(lw_dt_criteria *c, const lw_downtime_params *p, const lw_dt_loads *l);

/* The statistics of one row from its response (no allocation). */
void lw_dt_evaluate(const lw_dt_criteria *crit, const lw_dt_loads *loads, double duration_s,
                    const lw_dt_response *resp, lw_dt_row_result *out);

/* ---- the whole analysis ---- */
typedef struct lw_dt_layout {
    double length, crest;
    lw_terminal_shore shore;
    double downtime_pct;
    double exceedance_pct[LW_DT_MAX_CRITERIA];
    unsigned flags; /* wave-field validity warnings of its runs (terminal.h row flags) */
} lw_dt_layout;

typedef struct lw_downtime_result {
    lw_dt_criteria criteria;
    lw_dt_loads loads;
    int n_layouts, n_rows;
    lw_dt_layout *layouts;
    lw_dt_row_result *rows;  /* [layout * n_rows + row] */
    int n_directions, n_nodes;
    double directions_deg[LW_DT_MAX_DIRECTIONS];
    double nodes_tp[LW_DT_MAX_NODES];
    int nodes_exact;         /* the nodes are the table's own peak periods */
    int n_hs_nodes;
    double nodes_hs[LW_DT_MAX_NODES];
    int hs_nodes_exact;      /* the H_s nodes are the table's own heights */
    double time_terminal, time_rows; /* s */
    int terminal_runs;
    /* LW_DT_SCHEME_TRANSFER: the transfer functions of each layout x direction on one
     * frequency grid (terminal.h, lw_terminal_tf); LW_DT_SCHEME_NODES: the node scheme above
     * (directionally spread climates) */
    int scheme;
    int grid_n;                 /* frequency bins of the grid */
    double grid_f_lo, grid_df;  /* Hz */
    /* per direction and H_s node: the node's T_p, s (the probability-weighted mean T_p of the
     * direction's rows nearest to that H_s node) */
    double node_tp[LW_DT_MAX_DIRECTIONS][LW_DT_MAX_NODES];
    double cpu_transfer, cpu_rows; /* thread CPU time, s: building the transfer functions, rows */
} lw_downtime_result;
enum { LW_DT_SCHEME_NODES = 0, LW_DT_SCHEME_TRANSFER = 1 };
#define LW_DT_MAX_GRID 400 /* frequency bins of the transfer functions' grid */

/* Run: hull once, the terminal per layout x direction x node, then every row. */
int lw_downtime_run(const lw_terminal_params *tp, const lw_downtime_params *dp,
                    const lw_climate *climate, lw_downtime_result **result, lw_error *err);
void lw_downtime_result_free(lw_downtime_result **result);


/* DIR/downtime.csv, downtime_by_sea_state.csv, downtime_layouts.csv, downtime_target.csv */
int lw_downtime_write(const char *dir, const lw_terminal_params *tp, const lw_downtime_params *dp,
                      const lw_climate *climate, const lw_downtime_result *r, lw_error *err);
/* Layout id "L600_R2_1:40" of downtime.csv. */
void lw_dt_layout_id(const lw_dt_layout *l, char *buf, int size);
/* 1 when layout l is the first of its shore (the same kind and slope) in r's list: the
 * per-shore reports (target layout) visit each shore once this way. */
int lw_dt_first_of_shore(const lw_downtime_result *r, int l);
/* Per shore: the shortest breakwater (then the lowest crest) with downtime <= target;
 * index into layouts or -1. */
int lw_dt_target_layout(const lw_downtime_result *r, double target_pct,
                        const lw_terminal_shore *shore);
/* gnuplot script of plot which (0: downtime against L_b, one curve per crest height, target
 * line; 1: against R_c, one curve per length), for the shore held fixed; reads
 * downtime_layouts.csv.  1 when it does not apply. */
#define LW_DT_N_PLOTS 2
int lw_downtime_plot_script(int which, const lw_terminal_params *tp, const lw_downtime_params *dp,
                            char *name, int name_size, char *script, int script_size,
                            lw_error *err);

#endif

/* case.h: a leeward case, typed, with defaults and validation.  The YAML reader
 * (case_yaml.c) fills it; every analysis reads it.  Validation messages name the
 * key and the allowed range; the reader prefixes them with file:line:column. */
#ifndef LW_CASE_H
#define LW_CASE_H

#include <stddef.h>

#include "hydro_types.h"
#include "lw_error.h"
#include "mooring.h"
#include "terminal.h"
#include "downtime.h"
#include "wavefield.h"

#define LW_CASE_MAX_FREQUENCIES 100000
#define LW_CASE_MAX_LINES 64
#define LW_CASE_MAX_MOTION_LINES 64 /* = LW_MOTION_MAX_LINES: line groups with a body (all of them) */
#define LW_CASE_MAX_PERIODS 1000
#define LW_CASE_MAX_DIRECTIONS 100
#define LW_CASE_MAX_PROBES 10000

enum lw_section_shape { LW_SHAPE_RECTANGLE = 0, LW_SHAPE_MESH = 1 };
enum lw_method { LW_METHOD_FEM = 0, LW_METHOD_EIGENFUNCTION = 1 };
enum lw_viscous_kind { LW_VISCOUS_NONE = 0, LW_VISCOUS_SEPARATION = 1 };
enum lw_sea_kind { LW_SEA_NONE = 0, LW_SEA_BRETSCHNEIDER, LW_SEA_PIERSON_MOSKOWITZ,
                   LW_SEA_JONSWAP };

/* drift.linearise_about: the state the mooring is linearised about for the first-order
 * motions when the run solves an offset equilibrium (a sea state and mooring lines) */
enum { LW_LINEARISE_OFFSET = 0, LW_LINEARISE_REST = 1 };
/* drift.qtf: the difference-frequency QTF of the slow-drift force spectrum: Newman's
 * approximation from the mean drift (default) or the 2D section's own (its quadratic part,
 * src/motion/qtf.h) */
enum { LW_QTF_NEWMAN = 0, LW_QTF_FULL = 1 };

/* Where each key of the file was found, to point error messages at it. */

typedef struct lw_case_locator lw_case_locator;
/* "file:line:column" of a dotted key path ("water.depth", "mooring.lines[1].length"),
 * or of the nearest enclosing key found; "file" alone when unknown. */
const char *lw_case_where(const lw_case_locator *loc, const char *key_path, char *buf,
                          size_t size);
/* A module's validation message starts with the key it names ("breakwater.length = -3 m:
 * ..."): prefix it with that key's file:line:column.  Returns err->code. */
int lw_case_error_at_key(const lw_case_locator *loc, lw_error *err);

typedef struct lw_case {
    char source[1024]; /* the case file's path, or "(built-in)" */
    lw_water water;

    struct {
        int shape;          /* enum lw_section_shape */
        double breadth;     /* m */
        double draft;       /* m */
        char mesh_file[1024];
        int has_length;     /* section.length given */
        double length;      /* section.length, m: the structure's length for the 3D exports
                               of a case without a body */
    } section;
    double rotation_x, rotation_z; /* (x_c, z_c), m */

    int n_frequencies;
    double *frequencies_hz; /* sorted ascending, distinct, > 0 (owned) */

    int method; /* enum lw_method */
    struct {
        int refinement;        /* 0 = default mesh */
        int radiation;         /* LW_RADIATION_DTN / LW_RADIATION_DAMPER */
        double radiation_distance; /* X_R, m; 0 = automatic */
        int evanescent_modes;  /* 0 = automatic */
        int threads;           /* 0 = all cores */
        int solver;            /* enum lw_fem_solver (hydro_fem.h): LW_FEM_SOLVER_AUTO (default),
                                * _CONDENSED, _SPARSE (UMFPACK per frequency) */
        long max_unknowns;     /* largest FEM system allowed; 0 = sized to the machine's memory */
    } fem;
    int eigen_modes; /* 0 = automatic */

    int has_body;
    struct {
        double mass;         /* kg, whole structure */
        double cog_x, cog_z; /* m */
        double roll_inertia; /* kg m^2 about the CoG, whole structure */
        double length;       /* m, along the breakwater axis */
        int allow_imbalance; /* body.allow_imbalance: run with a vertical imbalance > 5 % */
        char mass_where[1100]; /* file:line:column of body.mass (messages after reading) */
    } body;
    double roll_damping_fraction; /* external roll damping, fraction of critical; 0 = none */
    struct {
        double linear[3];    /* damping.linear: sway, heave (N s/m), roll (N m s/rad), whole */
        double quadratic[3]; /* damping.quadratic: N s^2/m^2, N s^2/m^2, N m s^2/rad^2 */
        int viscous;         /* enum lw_viscous_kind */
        int n_corners;       /* damping.corners (0 = detect from the contour) */
        double corner_x[16], corner_z[16];
        double kinematic_viscosity; /* m^2/s, default 1.0e-6 (fresh water, 20 C) */
    } damping;
    int has_wave_height;
    double wave_height; /* waves.height (m): regular-wave RAOs at this height */
    /* mean and slow drift, offset equilibrium and line loads (issue 13) */
    struct {
        double low_frequency_damping; /* sway, fraction of critical (default 0.05) */
        int linearise_about;          /* LW_LINEARISE_OFFSET (default) or LW_LINEARISE_REST:
                                       * the mooring state of the first-order motions */
        int qtf;                      /* LW_QTF_NEWMAN (default) or LW_QTF_FULL */
    } drift;
    struct {
        double current_speed;    /* steady current along +x, m/s (default 0) */
        double drag_coefficient; /* C_d on the draft, -, (default 1.0) */
        double wind_force;       /* steady wind force along +x per m of structure, N/m */
    } environment;
    struct {
        double duration_h;    /* storm duration for the expected maximum, h (default 3) */
        double safety_factor; /* required MBL / max tension (default 2.0: API RP 2SK intact,
                                 quasi-static line analysis) */
    } design;

    int n_lines;
    lw_line_spec lines[LW_CASE_MAX_LINES];

    struct {
        int spectrum; /* enum lw_sea_kind, LW_SEA_NONE when the case has no sea_state */
        double hs;    /* m */
        double fp_hz; /* Hz (from fp_hz or 1/tp_s) */
        double tp_s;  /* s as written, 0 when the case gave fp_hz (messages name its key) */
        double gamma; /* JONSWAP peak enhancement */
        /* wave field only: */
        double direction_deg;   /* mean direction of travel (docs/conventions.md), deg */
        double spreading_s_max; /* Goda's s_max; 0 = long-crested */
        int components;         /* frequency components */
        int direction_bins;     /* direction components (1 = long-crested) */
    } sea_state;

    /* Plan-view wave field (seed 000): breakwater, coast, waves, probes, map. */
    int has_breakwater;
    lw_breakwater breakwater; /* floating_transmission filled by the command */
    int has_coast;
    lw_coast coast;
    int n_periods, n_directions;
    double periods_s[LW_CASE_MAX_PERIODS];
    double directions_deg[LW_CASE_MAX_DIRECTIONS];
    double regular_height;
    int n_probes;
    lw_probe *probes; /* owned */
    int has_map;
    lw_map_grid map;

    /* The moored ship behind the breakwater (seed 000): built from the seed's defaults,
     * the case's water, breakwater, coast and sea state, and the 'terminal' keys. */
    int has_terminal;
    lw_terminal_params terminal;

    /* Wave climate and berth downtime (issue 17): the climate table (beside the case file
     * when relative; read by the downtime command) and the downtime keys. */
    int has_climate;
    char climate_file[1024];
    int has_downtime;
    lw_downtime_params downtime;

    char measured_file[1024]; /* compare: user's measured RAO/K_t CSV, "" = none */
    int flume_configuration;  /* compare: 1, 2, 3 for the seed's C1, C2, C3; 0 = not a flume case */

    /* other tools' formats (issue 18, src/interop): output.netcdf, output.wamit (a file
     * prefix, "" = none), output.wamit_ulen (WAMIT's length scale ULEN, m, default 1) */
    struct {
        int netcdf;
        char wamit_prefix[256];
        double wamit_ulen;
    } output;
} lw_case;

/* The built-in default case: the seed's flume pontoon in configuration C2 with the
 * Table 3 random sea f_p = 0.72 Hz (docs/reference-data.md §A). */
int lw_case_builtin_flume(lw_case *c, lw_error *err);
/* The same for configuration 1, 2, 3 (C1 water-level, C2 base, C3 crossed moorings) with
 * a Bretschneider sea H_s = 0.045 m at peak frequency fp_hz; 200 frequencies 0.2-2 Hz. */
int lw_case_builtin_flume_config(lw_case *c, int configuration, double fp_hz, lw_error *err);

/* Defaults of every optional key (water 1000 kg/m^3, g 9.81, method fem, ...). */
void lw_case_defaults(lw_case *c);

/* Check ranges and physical consistency; loc may be NULL (built-in cases). */
int lw_case_validate(const lw_case *c, const lw_case_locator *loc, lw_error *err);

void lw_case_free(lw_case *c);

/* The wave-field parameters of the case (arrays point into c; the floating breakwater's
 * transmission callback is left for the caller to set). */
void lw_case_wavefield_params(const lw_case *c, lw_wavefield_params *p); /* frees owned arrays (the struct itself is the caller's) */

/* Set the frequency list (copied, must be sorted ascending, distinct, > 0). */
int lw_case_set_frequencies(lw_case *c, const double *hz, int n, lw_error *err);

#endif

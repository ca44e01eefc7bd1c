/* case.c: defaults, validation and the built-in flume case (see case.h).
 * Every check names the key, the value and the allowed range; physically impossible
 * set-ups (draft >= depth, ...) are LW_EPHYSICS. */
#include "case.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "catenary.h"
#include "dispersion.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "water.h"

void lw_case_defaults(lw_case *c)
{
    double *keep = c->frequencies_hz;
    lw_probe *keep_probes = c->probes;
    memset(c, 0, sizeof *c);
    c->frequencies_hz = keep;
    c->probes = keep_probes;
    c->water.density = LW_FRESH_WATER_DENSITY;
    c->water.gravity = 9.81;
    c->method = LW_METHOD_FEM;
    c->fem.solver = LW_FEM_SOLVER_AUTO;
    c->sea_state.spectrum = LW_SEA_NONE;
    c->sea_state.gamma = 3.3;
    c->damping.kinematic_viscosity = 1.0e-6;
    c->drift.low_frequency_damping = 0.05;
    c->environment.drag_coefficient = 1.0;
    c->design.duration_h = 3.0;
    c->design.safety_factor = 2.0;
    c->output.wamit_ulen = 1.0;
    c->sea_state.direction_deg = -90.0;
    c->sea_state.components = 40;
    c->sea_state.direction_bins = 1;
    /* wave-field defaults: the library's own (fully reflecting rubble mound, beach) */
    lw_wavefield_params wp;
    lw_wavefield_params_defaults(&wp);
    c->breakwater = wp.breakwater;
    c->coast = wp.coast;
}

void lw_case_free(lw_case *c)
{
    if (!c)
        return;
    lw_free(c->frequencies_hz);
    c->frequencies_hz = NULL;
    c->n_frequencies = 0;
    lw_free(c->probes);
    c->probes = NULL;
    c->n_probes = 0;
}

int lw_case_set_frequencies(lw_case *c, const double *hz, int n, lw_error *err)
{
    if (n <= 0)
        return lw_fail(err, LW_EINVAL, "the frequency list is empty");
    double *copy = lw_malloc((size_t)n * sizeof *copy);
    if (!copy)
        return lw_fail(err, LW_ENOMEM, "out of memory for %d frequencies", n);
    memcpy(copy, hz, (size_t)n * sizeof *copy);
    lw_free(c->frequencies_hz);
    c->frequencies_hz = copy;
    c->n_frequencies = n;
    return LW_OK;
}

/* One range check: lo <= v <= hi (open ends with +-INFINITY), finite. */
static int check_range(const lw_case_locator *loc, const char *key, double v, double lo,
                       double hi, int lo_open, const char *unit, lw_error *err)
{
    int ok = isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (ok)
        return LW_OK;
    char where[1100], range[160];
    if (isinf(hi))
        snprintf(range, sizeof range, "%s %g %s", lo_open ? ">" : ">=", lo, unit);
    else
        snprintf(range, sizeof range, "%s%g to %g %s", lo_open ? "above " : "", lo, hi, unit);
    return lw_fail_key(err, LW_EINVAL, key,
                       "%s: key '%s' = %g is out of range (allowed: finite, %s)",
                       lw_case_where(loc, key, where, sizeof where), key, v, range);
}

static int validate_wavefield(const lw_case *c, const lw_case_locator *loc, lw_error *err);
static int validate_damping(const lw_case *c, const lw_case_locator *loc, lw_error *err);

#define RANGE(key, v, lo, hi, lo_open, unit) \
    LW_TRY(check_range(loc, (key), (v), (lo), (hi), (lo_open), (unit), err))

int lw_case_validate(const lw_case *c, const lw_case_locator *loc, lw_error *err)
{
    char where[1100];
    lw_water_fault wf; /* water.h: the limits every module checks */
    if (lw_water_check(&c->water, &wf)) {
        char key[32];
        snprintf(key, sizeof key, "water.%s", wf.name);
        RANGE(key, wf.value, 0.0, wf.max, 1, wf.unit);
    }
    if (c->section.shape == LW_SHAPE_RECTANGLE) {
        RANGE("section.breadth", c->section.breadth, 0.0, 1.0e5, 1, "m");
        RANGE("section.draft", c->section.draft, 0.0, 1.0e5, 1, "m");
        if (c->section.draft >= c->water.depth)
            return lw_fail(err, LW_EPHYSICS,
                           "%s: key 'section.draft' = %g m is not less than the water depth %g m: "
                           "the section would stand on the sea bed (a floating section needs "
                           "draft < depth)",
                           lw_case_where(loc, "section.draft", where, sizeof where),
                           c->section.draft, c->water.depth);
    }
    RANGE("rotation_centre.x", c->rotation_x, -1.0e5, 1.0e5, 0, "m");
    RANGE("rotation_centre.z", c->rotation_z, -1.0e5, 1.0e5, 0, "m");
    if (c->section.shape == LW_SHAPE_RECTANGLE && c->rotation_z <= -c->water.depth)
        return lw_fail(err, LW_EPHYSICS,
                       "%s: key 'rotation_centre.z' = %g m is at or below the sea bed (z = %g m)",
                       lw_case_where(loc, "rotation_centre.z", where, sizeof where),
                       c->rotation_z, -c->water.depth);
    if (c->method == LW_METHOD_EIGENFUNCTION && c->section.shape != LW_SHAPE_RECTANGLE)
        return lw_fail(err, LW_EINVAL,
                       "%s: key 'method' = eigenfunction works for rectangle sections only (use "
                       "method: fem for a mesh)",
                       lw_case_where(loc, "method", where, sizeof where));
    if (c->method == LW_METHOD_EIGENFUNCTION && c->drift.qtf == LW_QTF_FULL)
        return lw_fail(err, LW_EINVAL,
                       "%s: key 'drift.qtf' = full needs the body-surface potentials of the FEM "
                       "(method: fem); method: eigenfunction has only drift.qtf: newman",
                       lw_case_where(loc, "drift.qtf", where, sizeof where));
    RANGE("fem.refinement", c->fem.refinement, 0, 6, 0, "(levels)");
    RANGE("fem.radiation_distance", c->fem.radiation_distance, 0.0, 1.0e6, 0, "m (0 = automatic)");
    if (c->section.shape == LW_SHAPE_RECTANGLE && c->fem.radiation_distance > 0 &&
        c->fem.radiation_distance <= 0.5 * c->section.breadth)
        return lw_fail(err, LW_EPHYSICS,
                       "%s: key 'fem.radiation_distance' = %g m must exceed half the breadth "
                       "(%g m): the radiation boundary would cut the body",
                       lw_case_where(loc, "fem.radiation_distance", where, sizeof where),
                       c->fem.radiation_distance, 0.5 * c->section.breadth);
    RANGE("fem.evanescent_modes", c->fem.evanescent_modes, 0, 500, 0, "(0 = automatic)");
    RANGE("fem.threads", c->fem.threads, 0, 256, 0, "(0 = all cores)");
    RANGE("fem.max_unknowns", (double)c->fem.max_unknowns, 0, 1.0e9, 0,
          "(0 = sized to the machine's memory)");
    RANGE("eigenfunction.modes", c->eigen_modes, 0, 2000, 0, "(0 = automatic)");

    if (c->has_body) {
        RANGE("body.mass", c->body.mass, 0.0, 1.0e12, 1, "kg");
        RANGE("body.centre_of_gravity.x", c->body.cog_x, -1.0e5, 1.0e5, 0, "m");
        RANGE("body.centre_of_gravity.z", c->body.cog_z, -1.0e5, 1.0e5, 0, "m");
        RANGE("body.roll_inertia", c->body.roll_inertia, 0.0, 1.0e15, 1, "kg m^2");
        RANGE("body.length", c->body.length, 0.0, 1.0e5, 1, "m");
    }
    /* the exports of issue 18: section.length is the 3D length of a case without a body */
    if (c->section.has_length) {
        RANGE("section.length", c->section.length, 0.0, 1.0e5, 1, "m");
        if (c->has_body && c->section.length != c->body.length)
            return lw_fail(err, LW_EINVAL,
                           "%s: key 'section.length' = %g m differs from body.length = %g m: "
                           "give one length of the structure (section.length is for cases "
                           "without a body)",
                           lw_case_where(loc, "section.length", where, sizeof where),
                           c->section.length, c->body.length);
    }
    RANGE("output.wamit_ulen", c->output.wamit_ulen, 0.0, 1.0e5, 1, "m");
    for (const char *q = c->output.wamit_prefix; *q; ++q)
        if (*q == '/' || (unsigned char)*q < 0x21 || (unsigned char)*q > 0x7e ||
            c->output.wamit_prefix[0] == '.')
            return lw_fail(err, LW_EINVAL,
                           "%s: key 'output.wamit' must be a plain file name (printable, no "
                           "'/', no spaces, not starting with '.'): it names PREFIX.1, .3, .hst "
                           "in the output folder",
                           lw_case_where(loc, "output.wamit", where, sizeof where));
    RANGE("damping.roll_fraction", c->roll_damping_fraction, 0.0, 1.0, 0, "of critical");
    LW_TRY(validate_damping(c, loc, err));
    RANGE("drift.low_frequency_damping", c->drift.low_frequency_damping, 0.0, 1.0, 1,
          "of critical");
    RANGE("environment.current_speed", c->environment.current_speed, -20.0, 20.0, 0, "m/s");
    RANGE("environment.drag_coefficient", c->environment.drag_coefficient, 0.0, 10.0, 0, "-");
    RANGE("environment.wind_force", c->environment.wind_force, -1.0e8, 1.0e8, 0, "N/m");
    RANGE("design.duration_h", c->design.duration_h, 0.0, 1.0e4, 1, "h");
    RANGE("design.safety_factor", c->design.safety_factor, 1.0, 100.0, 0, "-");

    /* the equations of motion carry each line group's tension: at most 32 groups there */
    if (c->has_body && c->n_lines > LW_CASE_MAX_MOTION_LINES) {
        char key[64];
        snprintf(key, sizeof key, "mooring.lines[%d]", LW_CASE_MAX_MOTION_LINES);
        return lw_fail(err, LW_EINVAL,
                       "%s: key 'mooring.lines': %d line groups; a case with a body (the motion "
                       "analysis) takes at most %d (each group has a count of identical lines)",
                       lw_case_where(loc, key, where, sizeof where), c->n_lines,
                       LW_CASE_MAX_MOTION_LINES);
    }
    for (int i = 0; i < c->n_lines; ++i) {
        const lw_line_spec *l = &c->lines[i];
        char key[96];
#define LINE_KEY(suffix) (snprintf(key, sizeof key, "mooring.lines[%d].%s", i, suffix), key)
        RANGE(LINE_KEY("count"), l->count, 1, 1000, 0, "lines");
        RANGE(LINE_KEY("fairlead.x"), l->fairlead_x, -1.0e5, 1.0e5, 0, "m");
        RANGE(LINE_KEY("fairlead.z"), l->fairlead_z, -1.0e5, 1.0e5, 0, "m");
        RANGE(LINE_KEY("anchor.x"), l->anchor_x, -1.0e6, 1.0e6, 0, "m");
        RANGE(LINE_KEY("anchor.z"), l->anchor_z, -1.0e5, 1.0e5, 0, "m");
        RANGE(LINE_KEY("length"), l->length, 0.0, 1.0e6, 1, "m");
        RANGE(LINE_KEY("weight_in_water"), l->weight_in_water, 0.0, 1.0e7, 1, "N/m");
        RANGE(LINE_KEY("axial_stiffness"), l->axial_stiffness, 0.0, 1.0e15, 0,
              "N (0 = inextensible)");
        RANGE(LINE_KEY("breaking_load"), l->breaking_load, 0.0, 1.0e12, 0, "N (0 = not given)");
        if (l->anchor_z < -c->water.depth - 1e-9 * c->water.depth)
            return lw_fail(err, LW_EPHYSICS,
                           "%s: line '%s': anchor at z = %g m is below the sea bed (z = %g m)",
                           lw_case_where(loc, LINE_KEY("anchor.z"), where, sizeof where), l->name,
                           l->anchor_z, -c->water.depth);
        if (l->anchor_z >= l->fairlead_z)
            return lw_fail(err, LW_EPHYSICS,
                           "%s: line '%s': anchor (z = %g m) is not below the fairlead (z = %g m); "
                           "a catenary line hangs from the fairlead down to its anchor",
                           lw_case_where(loc, LINE_KEY("anchor.z"), where, sizeof where), l->name,
                           l->anchor_z, l->fairlead_z);
        for (int j = 0; j < i; ++j)
            if (strcmp(c->lines[j].name, l->name) == 0)
                return lw_fail(err, LW_EINVAL,
                               "%s: line name '%s' is used twice (lines %d and %d); names label "
                               "output columns and must be distinct",
                               lw_case_where(loc, LINE_KEY("name"), where, sizeof where), l->name,
                               j, i);
        for (const char *p = l->name; *p; ++p)
            if (*p == ',' || *p == '"' || *p == ' ' || (unsigned char)*p < 0x20 || *p == 0x7f)
                return lw_fail(err, LW_EINVAL,
                               "%s: line name '%s' may not contain spaces, commas, quotes or "
                               "control characters (it becomes a CSV column name)",
                               lw_case_where(loc, LINE_KEY("name"), where, sizeof where), l->name);
        /* the line must be able to hang between its fairlead and anchor: solve it now, so
         * a line too short for its anchor distance is refused at its key */
        lw_line_state state;
        if (lw_catenary_solve(l, 0.0, 0.0, &state, err) < 0)
            return lw_error_prefix(err, "%s: ",
                                   lw_case_where(loc, LINE_KEY("length"), where, sizeof where));
#undef LINE_KEY
    }

    if (c->has_breakwater) {
        if (!c->has_coast)
            return lw_fail(err, LW_EINVAL,
                           "%s: a case with a 'breakwater' needs a 'coast' (type: beach | rocky "
                           "| given | smooth)",
                           lw_case_where(loc, "breakwater", where, sizeof where));
        if (c->breakwater.type == LW_BREAKWATER_FLOATING &&
            (c->section.shape < 0 || !c->has_body))
            return lw_fail(err, LW_EINVAL,
                           "%s: breakwater type 'floating' takes its transmission from this "
                           "case's 'section', 'body' and 'mooring': give them",
                           lw_case_where(loc, "breakwater.type", where, sizeof where));
        LW_TRY(validate_wavefield(c, loc, err));
    }
    if (c->sea_state.spectrum != LW_SEA_NONE) {
        RANGE("sea_state.hs", c->sea_state.hs, 0.0, 100.0, 1, "m");
        RANGE("sea_state.fp_hz", c->sea_state.fp_hz, 0.0, 100.0, 1, "Hz (or tp_s > 0 s)");
        RANGE("sea_state.gamma", c->sea_state.gamma, 1.0, 20.0, 0, "");
    }
    return LW_OK;
}

/* damping.* and waves.height (issue 12) */
static int validate_damping(const lw_case *c, const lw_case_locator *loc, lw_error *err)
{
    static const char *const modes[3] = {"sway", "heave", "roll"};
    static const char *const lin_unit[3] = {"N s/m", "N s/m", "N m s/rad"};
    static const char *const quad_unit[3] = {"N s^2/m^2", "N s^2/m^2", "N m s^2/rad^2"};
    char key[64], where[1100];
    for (int j = 0; j < 3; ++j) {
        snprintf(key, sizeof key, "damping.linear.%s", modes[j]);
        LW_TRY(check_range(loc, key, c->damping.linear[j], 0.0, 1.0e15, 0, lin_unit[j], err));
        snprintf(key, sizeof key, "damping.quadratic.%s", modes[j]);
        LW_TRY(check_range(loc, key, c->damping.quadratic[j], 0.0, 1.0e15, 0, quad_unit[j], err));
    }
    RANGE("damping.kinematic_viscosity", c->damping.kinematic_viscosity, 0.0, 1.0e-2, 1, "m^2/s");
    for (int k = 0; k < c->damping.n_corners; ++k) {
        snprintf(key, sizeof key, "damping.corners[%d].x", k);
        LW_TRY(check_range(loc, key, c->damping.corner_x[k], -1.0e5, 1.0e5, 0, "m", err));
        snprintf(key, sizeof key, "damping.corners[%d].z", k);
        LW_TRY(check_range(loc, key, c->damping.corner_z[k], -1.0e5, 0.0, 0, "m (below the waterline)", err));
    }
    if (c->damping.n_corners > 0 && c->damping.viscous != LW_VISCOUS_SEPARATION)
        return lw_fail(err, LW_EINVAL,
                       "%s: key 'damping.corners' is used by 'damping.viscous: separation' only",
                       lw_case_where(loc, "damping.corners", where, sizeof where));
    if (c->damping.n_corners == 1)
        return lw_fail(err, LW_EINVAL,
                       "%s: key 'damping.corners' lists 1 corner (give at least two: the "
                       "separation model needs the corners that span the section)",
                       lw_case_where(loc, "damping.corners", where, sizeof where));
    if (c->has_wave_height) {
        double h = c->water.depth, hw = c->wave_height;
        if (!(isfinite(hw) && hw > 0))
            return lw_fail(err, LW_EINVAL,
                           "%s: key 'waves.height' = %g m is out of range (allowed: finite, > 0 m "
                           "and below breaking)",
                           lw_case_where(loc, "waves.height", where, sizeof where), hw);
        /* depth-limited breaking (McCowan 1894, H/h = 0.78) */
        if (hw > 0.78 * h)
            return lw_fail(err, LW_EPHYSICS,
                           "%s: key 'waves.height' = %g m exceeds the depth-limited breaking "
                           "height 0.78 h = %g m: such waves break",
                           lw_case_where(loc, "waves.height", where, sizeof where), hw, 0.78 * h);
        /* steepness-limited breaking (Michell 1893, H/L = 0.142) at the steepest (highest)
         * frequency of the case */
        for (int i = 0; i < c->n_frequencies; ++i) {
            double om = 2.0 * M_PI * c->frequencies_hz[i];
            double k = lw_wavenumber(om, h, c->water.gravity);
            double steep = hw * k / (2.0 * M_PI);
            if (steep > 0.142)
                return lw_fail(err, LW_EPHYSICS,
                               "%s: key 'waves.height' = %g m breaks at f = %g Hz of the case's "
                               "frequencies (H/L = %.4g > 0.142, L = %.4g m): lower the height or "
                               "the highest frequency",
                               lw_case_where(loc, "waves.height", where, sizeof where), hw,
                               c->frequencies_hz[i], steep, 2.0 * M_PI / k);
        }
    }
    return LW_OK;
}

void lw_case_wavefield_params(const lw_case *c, lw_wavefield_params *p)
{
    lw_wavefield_params_defaults(p);
    p->water = c->water;
    p->breakwater = c->breakwater;
    p->coast = c->coast;
    p->regular.n_periods = c->n_periods;
    p->regular.periods_s = c->periods_s;
    p->regular.n_directions = c->n_directions;
    p->regular.directions_deg = c->directions_deg;
    p->regular.height = c->regular_height;
    if (c->sea_state.spectrum == LW_SEA_PIERSON_MOSKOWITZ ||
        c->sea_state.spectrum == LW_SEA_JONSWAP) {
        p->has_sea_state = 1;
        p->sea_state.spectrum =
            c->sea_state.spectrum == LW_SEA_JONSWAP ? LW_WF_SPECTRUM_JONSWAP : LW_WF_SPECTRUM_PM;
        p->sea_state.hs = c->sea_state.hs;
        p->sea_state.tp = 1.0 / c->sea_state.fp_hz;
        p->sea_state.gamma = c->sea_state.spectrum == LW_SEA_JONSWAP ? c->sea_state.gamma : 1.0;
        p->sea_state.direction_deg = c->sea_state.direction_deg;
        p->sea_state.s_max = c->sea_state.spreading_s_max;
        p->sea_state.n_frequencies = c->sea_state.components;
        p->sea_state.n_directions = c->sea_state.direction_bins;
    }
    p->n_probes = c->n_probes;
    p->probes = c->probes;
    p->has_map = c->has_map;
    p->map = c->map;
}

/* The wave field's own validation, its message pointed at the key it names. */
static int validate_wavefield(const lw_case *c, const lw_case_locator *loc, lw_error *err)
{
    lw_wavefield_params p;
    lw_case_wavefield_params(c, &p);
    /* a floating breakwater's transmission comes from this case's own section, body and
     * mooring: the command builds it (and the wave field checks it then) */
    int st = lw_wavefield_params_check(&p, LW_WF_CHECK_DEFER_TRANSMISSION, err);
    if (st == LW_OK)
        return st;
    return lw_case_error_at_key(loc, err);
}

int lw_case_builtin_flume_config(lw_case *c, int configuration, double fp_hz, lw_error *err)
{
    if (configuration < 1 || configuration > 3)
        return lw_fail(err, LW_EINVAL, "flume configuration C%d: allowed C1, C2, C3",
                       configuration);
    memset(c, 0, sizeof *c); /* c may be uninitialised: own nothing before the defaults */
    lw_case_defaults(c);
    snprintf(c->source, sizeof c->source, "(built-in flume C%d)", configuration);
    /* docs/reference-data.md §A, Table 1 */
    c->water.depth = 2.35;
    c->section.shape = LW_SHAPE_RECTANGLE;
    c->section.breadth = 0.40;
    c->section.draft = 0.10;
    c->rotation_x = 0.0;
    c->rotation_z = 0.026;
    c->has_body = 1;
    c->body.mass = 150.5;
    c->body.cog_x = 0.0;
    c->body.cog_z = 0.026;
    c->body.roll_inertia = 5.33;
    c->body.length = 3.78;
    /* Table 2: two lines on each side, L = 2h = 4.7 m, chain 1.09 N/m submerged */
    lw_line_spec seaward = {.name = "seaward", .count = 2, .length = 4.7,
                            .weight_in_water = 1.09, .anchor_z = -2.35};
    lw_line_spec lee = seaward;
    snprintf(lee.name, sizeof lee.name, "lee");
    switch (configuration) {
    case 1: /* moored at water level */
        seaward.fairlead_x = -0.20, seaward.fairlead_z = 0.0, seaward.anchor_x = -4.25;
        lee.fairlead_x = 0.20, lee.fairlead_z = 0.0, lee.anchor_x = 4.25;
        break;
    case 2: /* moored at the base */
        seaward.fairlead_x = -0.15, seaward.fairlead_z = -0.10, seaward.anchor_x = -4.26;
        lee.fairlead_x = 0.15, lee.fairlead_z = -0.10, lee.anchor_x = 4.26;
        break;
    default: /* crossed at the base: each line runs under the pontoon to the far side */
        seaward.fairlead_x = 0.15, seaward.fairlead_z = -0.10, seaward.anchor_x = -3.96;
        lee.fairlead_x = -0.15, lee.fairlead_z = -0.10, lee.anchor_x = 3.96;
        break;
    }
    c->n_lines = 2;
    c->lines[0] = seaward;
    c->lines[1] = lee;
    c->flume_configuration = configuration;
    /* Table 3 sea state (H_s = 0.045 m, Bretschneider) */
    c->sea_state.spectrum = LW_SEA_BRETSCHNEIDER;
    c->sea_state.hs = 0.045;
    c->sea_state.fp_hz = fp_hz;
    double hz[200];
    for (int i = 0; i < 200; ++i)
        hz[i] = 0.2 + 1.8 * i / 199.0;
    LW_TRY(lw_case_set_frequencies(c, hz, 200, err));
    return lw_case_validate(c, NULL, err);
}

int lw_case_builtin_flume(lw_case *c, lw_error *err)
{
    return lw_case_builtin_flume_config(c, 2, 0.72, err);
}

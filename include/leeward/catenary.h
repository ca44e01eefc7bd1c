/* catenary.h: static equilibrium of one mooring line in the vertical x-z plane and its
 * linearised fairlead stiffness.  The line runs from an anchor to a fairlead on the body,
 * over a horizontal, frictionless sea bed.  The anchor is on the bed (anchor_height 0), or
 * raised above it (anchor_height > 0: a pile head, a clump on a slope): then the line hangs
 * free from the anchor and may dip below the anchor's level; it is solved as one fully
 * suspended catenary, and refused if its lowest point would reach the real bed (a line
 * lying on the bed below a raised anchor is not modelled).
 * Every regime a real line can be in is solved exactly (no small-sag approximation):
 *   - suspended: fully off the bed, with an angle at the anchor (seed 001 Fig. 2, l >= 0);
 *   - touchdown: part of the line lies on the bed (the seed's l < 0);
 *   - slack vertical: the lying part is slack, the line hangs vertically (H = 0);
 *   - taut: an elastic line that must stretch to reach (chord >= unstretched length).
 * Inextensible lines use the classical catenary; elastic lines (EA > 0 finite) the
 * extensible catenary of Irvine (1981, "Cable structures", ch. 2), both with the
 * frictionless lying part treated explicitly. */
#ifndef LW_CATENARY_H
#define LW_CATENARY_H

#include "lw_error.h"

/* An inextensible line must be longer than its chord by at least this fraction (below it,
 * the sag and the stiffness are round-off; give the line's axial stiffness instead). */
#define LW_CATENARY_MIN_SLACK 1e-10

/* One line definition (count identical lines in parallel, same fairlead and anchor). */
typedef struct lw_line_spec {
    char name[64];           /* NUL-terminated; no commas, quotes or newlines (CSV field) */
    int count;               /* identical lines in parallel, >= 1 */
    double fairlead_x, fairlead_z; /* on the body, at rest, m */
    double anchor_x, anchor_z;     /* on the bed, m; must be below the fairlead */
    double length;           /* unstretched length, m, > 0 */
    double weight_in_water;  /* submerged weight per unit unstretched length, N/m, > 0 */
    double axial_stiffness;  /* EA, N; 0 or +inf = inextensible */
    double anchor_height;    /* height of the anchor above the sea bed, m, >= 0; 0 = on the bed */
    double breaking_load;    /* N; 0 = not given (then no utilisation is reported) */
} lw_line_spec;

enum lw_line_regime {
    LW_LINE_SUSPENDED = 0,
    LW_LINE_TOUCHDOWN = 1,
    LW_LINE_SLACK_VERTICAL = 2,
    LW_LINE_TAUT = 3
};

/* The solved line.  Forces and stiffness are for ONE line of the group. */
typedef struct lw_line_state {
    int regime;                 /* enum lw_line_regime */
    double H, V;                /* horizontal and vertical tension at the fairlead, N (>= 0) */
    double tension_fairlead;    /* sqrt(H^2 + V^2), N */
    double angle_fairlead_deg;  /* line angle at the fairlead, from the horizontal */
    double angle_anchor_deg;    /* line angle at the anchor, from the horizontal (0 when lying;
                                   < 0 when the line leaves a raised anchor downwards) */
    double suspended_length;    /* unstretched length off the bed, m */
    double grounded_length;     /* unstretched length lying on the bed, m */
    double extension_l;         /* seed's hypothetical extension l = V/w - L (Fig. 2), m;
                                   < 0: touchdown, -l is the grounded length (anchor on
                                   the bed); with a raised anchor, < 0 means the line's
                                   lowest point is -l from the anchor along the line */
    double lowest_z;            /* lowest point of the line, m (the anchor's z when the line
                                   rises from it; the bed when it lies on it) */
    double fairlead_stiffness[2][2]; /* restoring stiffness -d(Fx, Fz on body)/d(x, z of
                                   fairlead), N/m; symmetric positive semi-definite */
    double force_x, force_z;    /* force of the line on the body, N (points towards the anchor
                                   side horizontally, downwards vertically) */
    double span_x, span_z;      /* |x_anchor - x_fairlead| and z_fairlead - z_anchor, m */
} lw_line_state;

/* Solve the line with its fairlead displaced by (dx, dz) from the rest position in
 * `line` (pass 0, 0 for the rest state; finite differences use other values).
 * Refuses with LW_EPHYSICS (message with the numbers): NaN/inf inputs, count < 1,
 * length or weight <= 0, EA < 0, anchor_height < 0, the anchor at or above the fairlead,
 * an inextensible line too short to reach its anchor, a line from a raised anchor that would
 * reach the bed (or hang slack straight below the fairlead).  LW_EINVAL for NULL pointers; LW_ENUMERIC if the
 * safeguarded iteration fails (not expected for valid input). */
int lw_catenary_solve(const lw_line_spec *line, double dx, double dz, lw_line_state *state,
                      lw_error *err);

/* Check a line definition (the rest geometry) without solving it; same codes as above. */
int lw_line_spec_check(const lw_line_spec *line, lw_error *err);

/* "suspended", "touchdown", "slack_vertical", "taut" (the CSV spelling), "?" otherwise. */
const char *lw_line_regime_name(int regime);

#endif

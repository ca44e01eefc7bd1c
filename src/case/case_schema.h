/* case_schema.h: the libcyaml schema of a case file and the raw structs it loads
 * into (optional scalars are pointers: NULL when the key is absent).  Only the case
 * reader includes this.  The typed case is case.h. */
#ifndef LW_CASE_SCHEMA_H
#define LW_CASE_SCHEMA_H

#include <cyaml/cyaml.h>
#include <stdbool.h>

typedef struct raw_point { double x, z; } raw_point;
typedef struct raw_point_opt { double *x, *z; } raw_point_opt;

typedef struct raw_water { double depth; double *density, *gravity; } raw_water;
typedef struct raw_section { char *shape; double *breadth, *draft; char *file; double *length; } raw_section;
typedef struct raw_frequencies {
    double *hz; unsigned hz_count;
    double *from_hz, *to_hz; long *count;
} raw_frequencies;
typedef struct raw_fem {
    long *refinement; char *radiation; double *radiation_distance;
    long *evanescent_modes; long *threads; char *solver;
    long *max_unknowns;
} raw_fem;
typedef struct raw_eigen { long *modes; } raw_eigen;
typedef struct raw_body {
    double mass; raw_point_opt *centre_of_gravity; double roll_inertia; double length;
    bool *allow_imbalance;
} raw_body;
typedef struct raw_modes3 { double *sway, *heave, *roll; } raw_modes3;
typedef struct raw_damping {
    double *roll_fraction; raw_modes3 *linear, *quadratic; char *viscous;
    raw_point *corners; unsigned corners_count; double *kinematic_viscosity;
} raw_damping;
typedef struct raw_waves { double height; } raw_waves;
/* mean and slow drift, offset equilibrium, line loads (issue 13) */
typedef struct raw_drift {
    double *low_frequency_damping;
    char *linearise_about;
    char *qtf;
} raw_drift;
typedef struct raw_environment {
    double *current_speed, *drag_coefficient, *wind_force;
} raw_environment;
typedef struct raw_design { double *duration_h, *safety_factor; } raw_design;
typedef struct raw_line {
    char *name; long *count; raw_point *fairlead; raw_point *anchor;
    double length; double weight_in_water; double *axial_stiffness; double *breaking_load;
} raw_line;
typedef struct raw_mooring { raw_line *lines; unsigned lines_count; } raw_mooring;
typedef struct raw_sea_state {
    char *spectrum; double hs; double *fp_hz, *tp_s, *gamma;
    double *direction_deg, *spreading_s_max; long *components, *direction_bins;
} raw_sea_state;
typedef struct raw_breakwater {
    double length, distance_from_coast; double *crest_height, *crest_width;
    char *seaward_slope; char *type; double *reflection;
} raw_breakwater;
typedef struct raw_coast { char *type; char *slope; double *reflection; } raw_coast;
typedef struct raw_regular {
    double *periods_s; unsigned periods_s_count;
    double *directions_deg; unsigned directions_deg_count;
    double height;
} raw_regular;
typedef struct raw_probe { char *name; double x, y; } raw_probe;
typedef struct raw_terminal_ship {
    double *length_pp, *beam, *draft, *block_coefficient, *midship_coefficient;
    double *parallel_midbody; long *strips;
    double *kg, *roll_gyradius, *pitch_gyradius, *bilge_keel_height, *bilge_keel_length;
} raw_terminal_ship;
typedef struct raw_lf_damping { double *surge, *sway, *yaw; } raw_lf_damping;
typedef struct raw_terminal_mooring {
    double *pretension, *wire_axial_stiffness, *tail_length, *fender_stiffness;
} raw_terminal_mooring;
typedef struct raw_study {
    double *breakwater_lengths; unsigned breakwater_lengths_count;
    double *crest_heights; unsigned crest_heights_count;
    char **shores; unsigned shores_count;
    double *directions_deg; unsigned directions_deg_count;
} raw_study;
typedef struct raw_transfer { double *from_hz, *to_hz; long *count; double *direction_deg; } raw_transfer;
typedef struct raw_terminal {
    double *jetty_distance, *ship_x; raw_terminal_ship *ship; raw_lf_damping *low_frequency_damping;
    raw_terminal_mooring *mooring; raw_study *study; raw_transfer *transfer;
    long *mesh_refinement; long *threads;
    char *radiation_damping;
} raw_terminal;
/* wave climate and berth downtime (issue 17) */
typedef struct raw_climate {
    char *file; char *spectrum; double *gamma, *spreading_s_max; long *direction_bins;
} raw_climate;
typedef struct raw_dt_limits {
    double *surge_peak_to_peak_m, *surge_amplitude_m, *sway_peak_to_peak_m, *sway_amplitude_m;
    double *heave_peak_to_peak_m, *heave_amplitude_m, *roll_peak_to_peak_deg, *roll_amplitude_deg;
    double *pitch_peak_to_peak_deg, *pitch_amplitude_deg, *yaw_peak_to_peak_deg, *yaw_amplitude_deg;
} raw_dt_limits;
typedef struct raw_dt_loads {
    double *tail_mbl_fraction, *wire_mbl, *wire_mbl_fraction, *fender_rated_reaction;
} raw_dt_loads;
typedef struct raw_downtime {
    double *duration_h, *target_pct, *reference_hs; long *tp_nodes, *hs_nodes; char *ship_type;
    raw_dt_limits *limits; raw_dt_loads *loads;
} raw_downtime;
typedef struct raw_map { double x_min, x_max, y_min, y_max; long nx, ny; } raw_map;
typedef struct raw_compare { char *measured; char *configuration; } raw_compare;
/* other tools' formats (issue 18) */
typedef struct raw_output { bool *netcdf; char *wamit; double *wamit_ulen; } raw_output;

typedef struct raw_case {
    raw_water *water;
    raw_section *section;
    raw_point_opt *rotation_centre;
    raw_frequencies *frequencies;
    char *method;
    raw_fem *fem;
    raw_eigen *eigenfunction;
    raw_body *body;
    raw_damping *damping;
    raw_waves *waves;
    raw_mooring *mooring;
    raw_sea_state *sea_state;
    raw_compare *compare;
    raw_breakwater *breakwater;
    raw_coast *coast;
    raw_regular *regular;
    raw_probe *probes; unsigned probes_count;
    raw_map *map;
    raw_terminal *terminal;
    raw_drift *drift;
    raw_environment *environment;
    raw_design *design;
    raw_climate *climate;
    raw_downtime *downtime;
    raw_output *output;
} raw_case;

extern const cyaml_schema_value_t lw_raw_case_schema;

#endif

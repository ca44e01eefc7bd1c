/* case_schema.c: the libcyaml schema of a case file (see case_schema.h).  Every key
 * a user may write is here; libcyaml refuses the rest. */
#include "case_schema.h"

#include "terminal.h" /* LW_TERMINAL_MAX_LIST: the study lists are copied into its arrays */

#define OPT (CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL)

static const cyaml_schema_field_t point_fields[] = {
    CYAML_FIELD_FLOAT("x", CYAML_FLAG_DEFAULT, raw_point, x),
    CYAML_FIELD_FLOAT("z", CYAML_FLAG_DEFAULT, raw_point, z),
    CYAML_FIELD_END};
static const cyaml_schema_field_t point_opt_fields[] = {
    CYAML_FIELD_FLOAT_PTR("x", OPT, raw_point_opt, x),
    CYAML_FIELD_FLOAT_PTR("z", OPT, raw_point_opt, z),
    CYAML_FIELD_END};

static const cyaml_schema_field_t water_fields[] = {
    CYAML_FIELD_FLOAT("depth", CYAML_FLAG_DEFAULT, raw_water, depth),
    CYAML_FIELD_FLOAT_PTR("density", OPT, raw_water, density),
    CYAML_FIELD_FLOAT_PTR("gravity", OPT, raw_water, gravity),
    CYAML_FIELD_END};

static const cyaml_schema_field_t section_fields[] = {
    CYAML_FIELD_STRING_PTR("shape", CYAML_FLAG_POINTER, raw_section, shape, 1, 64),
    CYAML_FIELD_FLOAT_PTR("breadth", OPT, raw_section, breadth),
    CYAML_FIELD_FLOAT_PTR("draft", OPT, raw_section, draft),
    CYAML_FIELD_STRING_PTR("file", OPT, raw_section, file, 1, 1000),
    CYAML_FIELD_FLOAT_PTR("length", OPT, raw_section, length),
    CYAML_FIELD_END};

static const cyaml_schema_value_t float_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};

static const cyaml_schema_field_t frequency_fields[] = {
    CYAML_FIELD_SEQUENCE("hz", OPT, raw_frequencies, hz, &float_entry, 0, 100000),
    CYAML_FIELD_FLOAT_PTR("from_hz", OPT, raw_frequencies, from_hz),
    CYAML_FIELD_FLOAT_PTR("to_hz", OPT, raw_frequencies, to_hz),
    CYAML_FIELD_INT_PTR("count", OPT, raw_frequencies, count),
    CYAML_FIELD_END};

static const cyaml_schema_field_t fem_fields[] = {
    CYAML_FIELD_INT_PTR("refinement", OPT, raw_fem, refinement),
    CYAML_FIELD_STRING_PTR("radiation", OPT, raw_fem, radiation, 1, 64),
    CYAML_FIELD_FLOAT_PTR("radiation_distance", OPT, raw_fem, radiation_distance),
    CYAML_FIELD_INT_PTR("evanescent_modes", OPT, raw_fem, evanescent_modes),
    CYAML_FIELD_INT_PTR("threads", OPT, raw_fem, threads),
    CYAML_FIELD_STRING_PTR("solver", OPT, raw_fem, solver, 1, 64),
    CYAML_FIELD_INT_PTR("max_unknowns", OPT, raw_fem, max_unknowns),
    CYAML_FIELD_END};

static const cyaml_schema_field_t eigen_fields[] = {
    CYAML_FIELD_INT_PTR("modes", OPT, raw_eigen, modes),
    CYAML_FIELD_END};

static const cyaml_schema_field_t body_fields[] = {
    CYAML_FIELD_FLOAT("mass", CYAML_FLAG_DEFAULT, raw_body, mass),
    CYAML_FIELD_MAPPING_PTR("centre_of_gravity", OPT, raw_body, centre_of_gravity,
                            point_opt_fields),
    CYAML_FIELD_FLOAT("roll_inertia", CYAML_FLAG_DEFAULT, raw_body, roll_inertia),
    CYAML_FIELD_FLOAT("length", CYAML_FLAG_DEFAULT, raw_body, length),
    CYAML_FIELD_BOOL_PTR("allow_imbalance", OPT, raw_body, allow_imbalance),
    CYAML_FIELD_END};

static const cyaml_schema_field_t modes3_fields[] = {
    CYAML_FIELD_FLOAT_PTR("sway", OPT, raw_modes3, sway),
    CYAML_FIELD_FLOAT_PTR("heave", OPT, raw_modes3, heave),
    CYAML_FIELD_FLOAT_PTR("roll", OPT, raw_modes3, roll),
    CYAML_FIELD_END};
static const cyaml_schema_value_t corner_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_point, point_fields)};
static const cyaml_schema_field_t damping_fields[] = {
    CYAML_FIELD_FLOAT_PTR("roll_fraction", OPT, raw_damping, roll_fraction),
    CYAML_FIELD_MAPPING_PTR("linear", OPT, raw_damping, linear, modes3_fields),
    CYAML_FIELD_MAPPING_PTR("quadratic", OPT, raw_damping, quadratic, modes3_fields),
    CYAML_FIELD_STRING_PTR("viscous", OPT, raw_damping, viscous, 1, 64),
    CYAML_FIELD_SEQUENCE("corners", OPT, raw_damping, corners, &corner_entry, 0, 16),
    CYAML_FIELD_FLOAT_PTR("kinematic_viscosity", OPT, raw_damping, kinematic_viscosity),
    CYAML_FIELD_END};
static const cyaml_schema_field_t waves_fields[] = {
    CYAML_FIELD_FLOAT("height", CYAML_FLAG_DEFAULT, raw_waves, height),
    CYAML_FIELD_END};

static const cyaml_schema_field_t drift_fields[] = {
    CYAML_FIELD_FLOAT_PTR("low_frequency_damping", OPT, raw_drift, low_frequency_damping),
    CYAML_FIELD_STRING_PTR("linearise_about", OPT, raw_drift, linearise_about, 1, 16),
    CYAML_FIELD_STRING_PTR("qtf", OPT, raw_drift, qtf, 1, 16),
    CYAML_FIELD_END};

static const cyaml_schema_field_t environment_fields[] = {
    CYAML_FIELD_FLOAT_PTR("current_speed", OPT, raw_environment, current_speed),
    CYAML_FIELD_FLOAT_PTR("drag_coefficient", OPT, raw_environment, drag_coefficient),
    CYAML_FIELD_FLOAT_PTR("wind_force", OPT, raw_environment, wind_force),
    CYAML_FIELD_END};

static const cyaml_schema_field_t design_fields[] = {
    CYAML_FIELD_FLOAT_PTR("duration_h", OPT, raw_design, duration_h),
    CYAML_FIELD_FLOAT_PTR("safety_factor", OPT, raw_design, safety_factor),
    CYAML_FIELD_END};

static const cyaml_schema_field_t line_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, raw_line, name, 1, 200),
    CYAML_FIELD_INT_PTR("count", OPT, raw_line, count),
    CYAML_FIELD_MAPPING_PTR("fairlead", CYAML_FLAG_POINTER, raw_line, fairlead, point_fields),
    CYAML_FIELD_MAPPING_PTR("anchor", CYAML_FLAG_POINTER, raw_line, anchor, point_fields),
    CYAML_FIELD_FLOAT("length", CYAML_FLAG_DEFAULT, raw_line, length),
    CYAML_FIELD_FLOAT("weight_in_water", CYAML_FLAG_DEFAULT, raw_line, weight_in_water),
    CYAML_FIELD_FLOAT_PTR("axial_stiffness", OPT, raw_line, axial_stiffness),
    CYAML_FIELD_FLOAT_PTR("breaking_load", OPT, raw_line, breaking_load),
    CYAML_FIELD_END};
static const cyaml_schema_value_t line_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_line, line_fields)};

static const cyaml_schema_field_t mooring_fields[] = {
    CYAML_FIELD_SEQUENCE("lines", CYAML_FLAG_POINTER, raw_mooring, lines, &line_entry, 0, 1000),
    CYAML_FIELD_END};

static const cyaml_schema_field_t sea_state_fields[] = {
    CYAML_FIELD_STRING_PTR("spectrum", CYAML_FLAG_POINTER, raw_sea_state, spectrum, 1, 64),
    CYAML_FIELD_FLOAT("hs", CYAML_FLAG_DEFAULT, raw_sea_state, hs),
    CYAML_FIELD_FLOAT_PTR("fp_hz", OPT, raw_sea_state, fp_hz),
    CYAML_FIELD_FLOAT_PTR("tp_s", OPT, raw_sea_state, tp_s),
    CYAML_FIELD_FLOAT_PTR("gamma", OPT, raw_sea_state, gamma),
    CYAML_FIELD_FLOAT_PTR("direction_deg", OPT, raw_sea_state, direction_deg),
    CYAML_FIELD_FLOAT_PTR("spreading_s_max", OPT, raw_sea_state, spreading_s_max),
    CYAML_FIELD_INT_PTR("components", OPT, raw_sea_state, components),
    CYAML_FIELD_INT_PTR("direction_bins", OPT, raw_sea_state, direction_bins),
    CYAML_FIELD_END};

static const cyaml_schema_field_t breakwater_fields[] = {
    CYAML_FIELD_FLOAT("length", CYAML_FLAG_DEFAULT, raw_breakwater, length),
    CYAML_FIELD_FLOAT("distance_from_coast", CYAML_FLAG_DEFAULT, raw_breakwater,
                      distance_from_coast),
    CYAML_FIELD_FLOAT_PTR("crest_height", OPT, raw_breakwater, crest_height),
    CYAML_FIELD_FLOAT_PTR("crest_width", OPT, raw_breakwater, crest_width),
    CYAML_FIELD_STRING_PTR("seaward_slope", OPT, raw_breakwater, seaward_slope, 1, 64),
    CYAML_FIELD_STRING_PTR("type", OPT, raw_breakwater, type, 1, 64),
    CYAML_FIELD_FLOAT_PTR("reflection", OPT, raw_breakwater, reflection),
    CYAML_FIELD_END};

static const cyaml_schema_field_t coast_fields[] = {
    CYAML_FIELD_STRING_PTR("type", CYAML_FLAG_POINTER, raw_coast, type, 1, 64),
    CYAML_FIELD_STRING_PTR("slope", OPT, raw_coast, slope, 1, 64),
    CYAML_FIELD_FLOAT_PTR("reflection", OPT, raw_coast, reflection),
    CYAML_FIELD_END};

static const cyaml_schema_field_t regular_fields[] = {
    CYAML_FIELD_SEQUENCE("periods_s", CYAML_FLAG_POINTER, raw_regular, periods_s, &float_entry, 1,
                         1000),
    CYAML_FIELD_SEQUENCE("directions_deg", CYAML_FLAG_POINTER, raw_regular, directions_deg,
                         &float_entry, 1, 100),
    CYAML_FIELD_FLOAT("height", CYAML_FLAG_DEFAULT, raw_regular, height),
    CYAML_FIELD_END};

static const cyaml_schema_field_t probe_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, raw_probe, name, 1, 200),
    CYAML_FIELD_FLOAT("x", CYAML_FLAG_DEFAULT, raw_probe, x),
    CYAML_FIELD_FLOAT("y", CYAML_FLAG_DEFAULT, raw_probe, y),
    CYAML_FIELD_END};
static const cyaml_schema_value_t probe_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_probe, probe_fields)};

static const cyaml_schema_field_t map_fields[] = {
    CYAML_FIELD_FLOAT("x_min", CYAML_FLAG_DEFAULT, raw_map, x_min),
    CYAML_FIELD_FLOAT("x_max", CYAML_FLAG_DEFAULT, raw_map, x_max),
    CYAML_FIELD_FLOAT("y_min", CYAML_FLAG_DEFAULT, raw_map, y_min),
    CYAML_FIELD_FLOAT("y_max", CYAML_FLAG_DEFAULT, raw_map, y_max),
    CYAML_FIELD_INT("nx", CYAML_FLAG_DEFAULT, raw_map, nx),
    CYAML_FIELD_INT("ny", CYAML_FLAG_DEFAULT, raw_map, ny),
    CYAML_FIELD_END};

static const cyaml_schema_field_t compare_fields[] = {
    CYAML_FIELD_STRING_PTR("measured", OPT, raw_compare, measured, 1, 1000),
    CYAML_FIELD_STRING_PTR("configuration", OPT, raw_compare, configuration, 1, 16),
    CYAML_FIELD_END};

static const cyaml_schema_field_t terminal_ship_fields[] = {
    CYAML_FIELD_FLOAT_PTR("length_pp", OPT, raw_terminal_ship, length_pp),
    CYAML_FIELD_FLOAT_PTR("beam", OPT, raw_terminal_ship, beam),
    CYAML_FIELD_FLOAT_PTR("draft", OPT, raw_terminal_ship, draft),
    CYAML_FIELD_FLOAT_PTR("block_coefficient", OPT, raw_terminal_ship, block_coefficient),
    CYAML_FIELD_FLOAT_PTR("midship_coefficient", OPT, raw_terminal_ship, midship_coefficient),
    CYAML_FIELD_FLOAT_PTR("parallel_midbody", OPT, raw_terminal_ship, parallel_midbody),
    CYAML_FIELD_INT_PTR("strips", OPT, raw_terminal_ship, strips),
    CYAML_FIELD_FLOAT_PTR("kg", OPT, raw_terminal_ship, kg),
    CYAML_FIELD_FLOAT_PTR("roll_gyradius", OPT, raw_terminal_ship, roll_gyradius),
    CYAML_FIELD_FLOAT_PTR("pitch_gyradius", OPT, raw_terminal_ship, pitch_gyradius),
    CYAML_FIELD_FLOAT_PTR("bilge_keel_height", OPT, raw_terminal_ship, bilge_keel_height),
    CYAML_FIELD_FLOAT_PTR("bilge_keel_length", OPT, raw_terminal_ship, bilge_keel_length),
    CYAML_FIELD_END};
static const cyaml_schema_field_t lf_damping_fields[] = {
    CYAML_FIELD_FLOAT_PTR("surge", OPT, raw_lf_damping, surge),
    CYAML_FIELD_FLOAT_PTR("sway", OPT, raw_lf_damping, sway),
    CYAML_FIELD_FLOAT_PTR("yaw", OPT, raw_lf_damping, yaw),
    CYAML_FIELD_END};
static const cyaml_schema_field_t terminal_mooring_fields[] = {
    CYAML_FIELD_FLOAT_PTR("pretension", OPT, raw_terminal_mooring, pretension),
    CYAML_FIELD_FLOAT_PTR("wire_axial_stiffness", OPT, raw_terminal_mooring, wire_axial_stiffness),
    CYAML_FIELD_FLOAT_PTR("tail_length", OPT, raw_terminal_mooring, tail_length),
    CYAML_FIELD_FLOAT_PTR("fender_stiffness", OPT, raw_terminal_mooring, fender_stiffness),
    CYAML_FIELD_END};
static const cyaml_schema_value_t string_entry = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 1, 64)};
static const cyaml_schema_field_t study_fields[] = {
    CYAML_FIELD_SEQUENCE("breakwater_lengths", OPT, raw_study, breakwater_lengths, &float_entry, 1, LW_TERMINAL_MAX_LIST),
    CYAML_FIELD_SEQUENCE("crest_heights", OPT, raw_study, crest_heights, &float_entry, 1, LW_TERMINAL_MAX_LIST),
    CYAML_FIELD_SEQUENCE("shores", OPT, raw_study, shores, &string_entry, 1, LW_TERMINAL_MAX_LIST),
    CYAML_FIELD_SEQUENCE("directions_deg", OPT, raw_study, directions_deg, &float_entry, 1, LW_TERMINAL_MAX_LIST),
    CYAML_FIELD_END};
static const cyaml_schema_field_t transfer_fields[] = {
    CYAML_FIELD_FLOAT_PTR("from_hz", OPT, raw_transfer, from_hz),
    CYAML_FIELD_FLOAT_PTR("to_hz", OPT, raw_transfer, to_hz),
    CYAML_FIELD_INT_PTR("count", OPT, raw_transfer, count),
    CYAML_FIELD_FLOAT_PTR("direction_deg", OPT, raw_transfer, direction_deg),
    CYAML_FIELD_END};
static const cyaml_schema_field_t terminal_fields[] = {
    CYAML_FIELD_FLOAT_PTR("jetty_distance", OPT, raw_terminal, jetty_distance),
    CYAML_FIELD_FLOAT_PTR("ship_x", OPT, raw_terminal, ship_x),
    CYAML_FIELD_MAPPING_PTR("ship", OPT, raw_terminal, ship, terminal_ship_fields),
    CYAML_FIELD_MAPPING_PTR("low_frequency_damping", OPT, raw_terminal, low_frequency_damping,
                            lf_damping_fields),
    CYAML_FIELD_MAPPING_PTR("mooring", OPT, raw_terminal, mooring, terminal_mooring_fields),
    CYAML_FIELD_MAPPING_PTR("study", OPT, raw_terminal, study, study_fields),
    CYAML_FIELD_MAPPING_PTR("transfer", OPT, raw_terminal, transfer, transfer_fields),
    CYAML_FIELD_INT_PTR("mesh_refinement", OPT, raw_terminal, mesh_refinement),
    CYAML_FIELD_INT_PTR("threads", OPT, raw_terminal, threads),
    CYAML_FIELD_STRING_PTR("radiation_damping", OPT, raw_terminal, radiation_damping, 1, 64),
    CYAML_FIELD_END};

/* wave climate and berth downtime (issue 17) */
static const cyaml_schema_field_t climate_fields[] = {
    CYAML_FIELD_STRING_PTR("file", OPT, raw_climate, file, 1, 1000),
    CYAML_FIELD_STRING_PTR("spectrum", OPT, raw_climate, spectrum, 1, 64),
    CYAML_FIELD_FLOAT_PTR("gamma", OPT, raw_climate, gamma),
    CYAML_FIELD_FLOAT_PTR("spreading_s_max", OPT, raw_climate, spreading_s_max),
    CYAML_FIELD_INT_PTR("direction_bins", OPT, raw_climate, direction_bins),
    CYAML_FIELD_END};
static const cyaml_schema_field_t dt_limits_fields[] = {
    CYAML_FIELD_FLOAT_PTR("surge_peak_to_peak_m", OPT, raw_dt_limits, surge_peak_to_peak_m),
    CYAML_FIELD_FLOAT_PTR("surge_amplitude_m", OPT, raw_dt_limits, surge_amplitude_m),
    CYAML_FIELD_FLOAT_PTR("sway_peak_to_peak_m", OPT, raw_dt_limits, sway_peak_to_peak_m),
    CYAML_FIELD_FLOAT_PTR("sway_amplitude_m", OPT, raw_dt_limits, sway_amplitude_m),
    CYAML_FIELD_FLOAT_PTR("heave_peak_to_peak_m", OPT, raw_dt_limits, heave_peak_to_peak_m),
    CYAML_FIELD_FLOAT_PTR("heave_amplitude_m", OPT, raw_dt_limits, heave_amplitude_m),
    CYAML_FIELD_FLOAT_PTR("roll_peak_to_peak_deg", OPT, raw_dt_limits, roll_peak_to_peak_deg),
    CYAML_FIELD_FLOAT_PTR("roll_amplitude_deg", OPT, raw_dt_limits, roll_amplitude_deg),
    CYAML_FIELD_FLOAT_PTR("pitch_peak_to_peak_deg", OPT, raw_dt_limits, pitch_peak_to_peak_deg),
    CYAML_FIELD_FLOAT_PTR("pitch_amplitude_deg", OPT, raw_dt_limits, pitch_amplitude_deg),
    CYAML_FIELD_FLOAT_PTR("yaw_peak_to_peak_deg", OPT, raw_dt_limits, yaw_peak_to_peak_deg),
    CYAML_FIELD_FLOAT_PTR("yaw_amplitude_deg", OPT, raw_dt_limits, yaw_amplitude_deg),
    CYAML_FIELD_END};
static const cyaml_schema_field_t dt_loads_fields[] = {
    CYAML_FIELD_FLOAT_PTR("tail_mbl_fraction", OPT, raw_dt_loads, tail_mbl_fraction),
    CYAML_FIELD_FLOAT_PTR("wire_mbl", OPT, raw_dt_loads, wire_mbl),
    CYAML_FIELD_FLOAT_PTR("wire_mbl_fraction", OPT, raw_dt_loads, wire_mbl_fraction),
    CYAML_FIELD_FLOAT_PTR("fender_rated_reaction", OPT, raw_dt_loads, fender_rated_reaction),
    CYAML_FIELD_END};
static const cyaml_schema_field_t downtime_fields[] = {
    CYAML_FIELD_FLOAT_PTR("duration_h", OPT, raw_downtime, duration_h),
    CYAML_FIELD_FLOAT_PTR("target_pct", OPT, raw_downtime, target_pct),
    CYAML_FIELD_FLOAT_PTR("reference_hs", OPT, raw_downtime, reference_hs),
    CYAML_FIELD_INT_PTR("tp_nodes", OPT, raw_downtime, tp_nodes),
    CYAML_FIELD_INT_PTR("hs_nodes", OPT, raw_downtime, hs_nodes),
    CYAML_FIELD_STRING_PTR("ship_type", OPT, raw_downtime, ship_type, 1, 64),
    CYAML_FIELD_MAPPING_PTR("limits", OPT, raw_downtime, limits, dt_limits_fields),
    CYAML_FIELD_MAPPING_PTR("loads", OPT, raw_downtime, loads, dt_loads_fields),
    CYAML_FIELD_END};

static const cyaml_schema_field_t output_fields[] = {
    CYAML_FIELD_BOOL_PTR("netcdf", OPT, raw_output, netcdf),
    CYAML_FIELD_STRING_PTR("wamit", OPT, raw_output, wamit, 1, 200),
    CYAML_FIELD_FLOAT_PTR("wamit_ulen", OPT, raw_output, wamit_ulen),
    CYAML_FIELD_END};

static const cyaml_schema_field_t case_fields[] = {
    CYAML_FIELD_MAPPING_PTR("water", CYAML_FLAG_POINTER, raw_case, water, water_fields),
    CYAML_FIELD_MAPPING_PTR("section", OPT, raw_case, section, section_fields),
    CYAML_FIELD_MAPPING_PTR("rotation_centre", OPT, raw_case, rotation_centre, point_opt_fields),
    CYAML_FIELD_MAPPING_PTR("frequencies", OPT, raw_case, frequencies, frequency_fields),
    CYAML_FIELD_STRING_PTR("method", OPT, raw_case, method, 1, 64),
    CYAML_FIELD_MAPPING_PTR("fem", OPT, raw_case, fem, fem_fields),
    CYAML_FIELD_MAPPING_PTR("eigenfunction", OPT, raw_case, eigenfunction, eigen_fields),
    CYAML_FIELD_MAPPING_PTR("body", OPT, raw_case, body, body_fields),
    CYAML_FIELD_MAPPING_PTR("damping", OPT, raw_case, damping, damping_fields),
    CYAML_FIELD_MAPPING_PTR("waves", OPT, raw_case, waves, waves_fields),
    CYAML_FIELD_MAPPING_PTR("mooring", OPT, raw_case, mooring, mooring_fields),
    CYAML_FIELD_MAPPING_PTR("sea_state", OPT, raw_case, sea_state, sea_state_fields),
    CYAML_FIELD_MAPPING_PTR("compare", OPT, raw_case, compare, compare_fields),
    CYAML_FIELD_MAPPING_PTR("breakwater", OPT, raw_case, breakwater, breakwater_fields),
    CYAML_FIELD_MAPPING_PTR("coast", OPT, raw_case, coast, coast_fields),
    CYAML_FIELD_MAPPING_PTR("regular", OPT, raw_case, regular, regular_fields),
    CYAML_FIELD_SEQUENCE("probes", OPT, raw_case, probes, &probe_entry, 0, 10000),
    CYAML_FIELD_MAPPING_PTR("map", OPT, raw_case, map, map_fields),
    CYAML_FIELD_MAPPING_PTR("terminal", OPT, raw_case, terminal, terminal_fields),
    CYAML_FIELD_MAPPING_PTR("drift", OPT, raw_case, drift, drift_fields),
    CYAML_FIELD_MAPPING_PTR("environment", OPT, raw_case, environment, environment_fields),
    CYAML_FIELD_MAPPING_PTR("design", OPT, raw_case, design, design_fields),
    CYAML_FIELD_MAPPING_PTR("climate", OPT, raw_case, climate, climate_fields),
    CYAML_FIELD_MAPPING_PTR("downtime", OPT, raw_case, downtime, downtime_fields),
    CYAML_FIELD_MAPPING_PTR("output", OPT, raw_case, output, output_fields),
    CYAML_FIELD_END};

const cyaml_schema_value_t lw_raw_case_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, raw_case, case_fields)};

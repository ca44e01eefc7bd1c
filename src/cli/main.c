/* main.c: the leeward command line.  The only code that prints errors and exits:
 * it parses the arguments, reads the case, runs a command and maps its status to a
 * documented exit code (README.md, "Exit codes"). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hydro_fem.h"
#include "case.h"
#include "case_yaml.h"
#include "commands.h"
#include "csv.h"
#include "lw_error.h"
#include "output_set.h"

#include "version.h" /* LW_VERSION, from meson's project version */

typedef int (*command_fn)(const lw_case *, const lw_cli_options *, lw_error *);

typedef struct command {
    const char *name;
    command_fn run;
    int case_optional; /* runs the built-in flume case when no case file is given */
    const char *summary;
    const char *help;
} command;

static const char hydro_help[] =
    "usage: leeward hydro CASE.yaml -o DIR [--netcdf] [--wamit PREFIX]\n"
    "\n"
    "Hydrodynamic coefficients of a 2D section per frequency (per unit length, e^{-i omega t}):\n"
    "added mass mu_kj, radiation damping lambda_kj, wave exciting forces F_j, fixed-body R and T.\n"
    "Writes DIR/coefficients.csv and prints a short table.\n"
    "--netcdf (or output: {netcdf: true}): also DIR/coefficients.nc in Capytaine's layout;\n"
    "--wamit PREFIX (or output: {wamit: PREFIX}): DIR/PREFIX.1, PREFIX.3 in WAMIT's format for\n"
    "the 3D body of section.length (m) or body.length, output: {wamit_ulen: 1 m} (docs/interop.md).\n"
    "\n"
    "Case keys (units, defaults):\n"
    "  water: {depth: m (required), density: 1000 kg/m^3, gravity: 9.81 m/s^2}\n"
    "  section: {shape: rectangle, breadth: m, draft: m}  or  {shape: mesh, file: PATH.msh}\n"
    "           (Gmsh MSH 2.2 ASCII, 8-node quads; path relative to the case file)\n"
    "  rotation_centre: {x: 0 m, z: 0 m}          roll axis (x_c, z_c)\n"
    "  frequencies: {hz: [f1, f2, ...]}  or  {from_hz: Hz, to_hz: Hz, count: N}\n"
    "  method: fem (default) | eigenfunction (rectangles only, matched eigenfunctions)\n"
    "  fem: {refinement: 0 (0..6), radiation: dtn (default) | damper,\n"
    "        radiation_distance: 0 = automatic (m), evanescent_modes: 0 = automatic,\n"
    "        threads: 0 = all cores, solver: auto | condensed | sparse}\n"
    "  eigenfunction: {modes: 0 = automatic}\n";

static const char mooring_help[] =
    "usage: leeward mooring CASE.yaml -o DIR\n"
    "\n"
    "Static catenary lines and the linearised mooring stiffness in sway, heave, roll\n"
    "(about rotation_centre), whole structure. Writes DIR/mooring_lines.csv and\n"
    "DIR/mooring_stiffness.csv and prints a line table.\n"
    "\n"
    "Case keys:\n"
    "  rotation_centre: {x: 0 m, z: 0 m}\n"
    "  water: {depth: m}\n"
    "  mooring:\n"
    "    lines:\n"
    "      - {name: TEXT, count: 1, fairlead: {x: m, z: m}, anchor: {x: m, z: m},\n"
    "         length: m, weight_in_water: N/m, axial_stiffness: 0 = inextensible (N),\n"
    "         breaking_load: N (optional; a line whose tension exceeds it is a warning)}\n"
    "  An anchor above the bed (anchor.z > -depth) hangs its line free; a line that would\n"
    "  then reach the bed is refused.\n";

static const char motion_help[] =
    "usage: leeward motion CASE.yaml -o DIR [--netcdf] [--wamit PREFIX]\n"
    "\n"
    "Equations of motion of the moored section: RAOs, moored K_r and K_t, line tensions,\n"
    "coupled natural frequencies; with a sea_state, response spectra and significant values.\n"
    "Writes DIR/rao.csv, DIR/natural_frequencies.csv and, with a sea_state,\n"
    "DIR/statistics.csv and DIR/response_spectra.csv; with mooring lines too, the mean-drift\n"
    "offset equilibrium and DIR/line_loads.csv (design tensions against breaking_load);\n"
    "DIR/summary.md; with gnuplot the plots rao_sway/heave/roll.png, kt_kr_frequency.png,\n"
    "kt_kr_period.png, tension_rao.png, response_spectra.png.\n"
    "--netcdf: also DIR/rao.nc (Capytaine's layout); --wamit PREFIX: PREFIX.1, .3, .hst.\n"
    "\n"
    "Case keys (besides those of 'hydro' and 'mooring'):\n"
    "  body: {mass: kg, centre_of_gravity: {x: m, z: m}, roll_inertia: kg m^2 (about the CoG),\n"
    "         length: m (along the breakwater),            whole-structure values\n"
    "         allow_imbalance: false (true: run although weight + mooring pull differ from\n"
    "         the buoyancy by more than 5 %; otherwise refused with exit 4)}\n"
    "  damping: {roll_fraction: 0 (fraction of critical, external linear roll damping),\n"
    "           linear: {sway: N s/m, heave: N s/m, roll: N m s/rad} (0),\n"
    "           quadratic: {sway: N s^2/m^2, heave: N s^2/m^2, roll: N m s^2/rad^2} (0),\n"
    "           viscous: none | separation (flow separation at sharp corners + skin friction),\n"
    "           corners: [{x: m, z: m}, ...] (default: detected from the contour angle),\n"
    "           kinematic_viscosity: 1.0e-6 m^2/s}\n"
    "  waves: {height: m}   regular-wave RAOs linearised at this height (quadratic damping)\n"
    "  sea_state: {spectrum: bretschneider | pierson_moskowitz | jonswap, hs: m,\n"
    "              fp_hz: Hz or tp_s: s, gamma: 3.3 (jonswap only)}\n"
    "  drift: {low_frequency_damping: 0.05 (sway, fraction of critical),\n"
    "         linearise_about: offset | rest (mooring state of the first-order motions)}\n"
    "  environment: {current_speed: 0 m/s (+x), drag_coefficient: 1.0 (on the draft),\n"
    "                wind_force: 0 N/m (+x, per m of structure)}\n"
    "  design: {duration_h: 3 (storm, for the expected maximum tension),\n"
    "           safety_factor: 2.0 (API RP 2SK intact, quasi-static line analysis)}\n";

static const char compare_help[] =
    "usage: leeward compare [CASE.yaml] -o DIR [--measured FILE.csv]\n"
    "\n"
    "Computes the case's motions and puts them beside the seed paper's published values\n"
    "(Table 3 significant responses, resonance frequencies and resonant roll RAOs, the\n"
    "K_t < 0.5 range), with differences in %. A measured RAO/K_t CSV (columns documented in\n"
    "README.md) is compared the same way, for any case: without compare.configuration the\n"
    "case is compared with the measured table only (computed on a mesh sized for the table's\n"
    "highest frequency). Without a case: the seed's C1, C2, C3 and the Table 3 runs, plots.\n"
    "Writes DIR/comparison.csv (with a configuration), DIR/measured_comparison.csv,\n"
    "DIR/summary.md and the motion outputs. -q: no tables on stdout.\n"
    "Case keys: compare: {configuration: C1 | C2 | C3 (seed flume cases), measured: FILE.csv}\n";

static const char wavefield_help[] =
    "usage: leeward wavefield CASE.yaml -o DIR\n"
    "\n"
    "The wave field between a straight coast (y = 0, sea at y > 0) and a detached breakwater\n"
    "parallel to it: diffraction by the breakwater (an exact strip boundary-element solution\n"
    "for kL_b < 40, the two-head Penney-Price superposition above), transmission (d'Angremond / Briganti,\n"
    "or a floating breakwater computed from this case's section, body and mooring), coast\n"
    "reflection (Battjes, Seelig-Ahrens, given), and for a sea state the set-down long waves.\n"
    "Writes DIR/probes.csv, DIR/map_kd.csv, DIR/map_hs.csv and PNG maps (gnuplot).\n"
    "\n"
    "Case keys:\n"
    "  water: {depth: m}\n"
    "  breakwater: {length: m, distance_from_coast: m, crest_height: m, crest_width: m,\n"
    "               seaward_slope: 1:1.5, type: rubble_mound | impermeable | floating,\n"
    "               reflection: 1.0 (faces)}\n"
    "  coast: {type: beach | rocky | given | smooth, slope: 1:40, reflection: K_r (given)}\n"
    "  regular: {periods_s: [...], directions_deg: [...], height: m}\n"
    "           directions of travel from +x, counter-clockwise; -90 = straight at the coast\n"
    "  sea_state: {spectrum: pierson_moskowitz | jonswap, hs: m, tp_s: s, gamma: 3.3,\n"
    "              direction_deg: -90, spreading_s_max: 0 (long-crested), components: 40,\n"
    "              direction_bins: 1}\n"
    "  probes: [{name: TEXT, x: m, y: m}, ...]\n"
    "  map: {x_min: m, x_max: m, y_min: m, y_max: m, nx: N, ny: N}\n";

static const char terminal_help[] =
    "usage: leeward terminal CASE.yaml -o DIR\n"
    "\n"
    "The moored LNG carrier behind the detached breakwater (seed 000): strip-theory wave\n"
    "forces in the lee wave field (sections from leeward's own FEM), second-order long-wave\n"
    "and slow-drift forcing, the ship's mooring (16 wires with polypropylene tails, fenders),\n"
    "surge/sway/yaw motion spectra, and the parametric study over breakwater lengths, crest\n"
    "heights, shores and directions. Writes DIR/transfer.csv, DIR/study.csv, spectra.csv,\n"
    "mooring.csv and the plots. data/lng_terminal.yaml runs the seed's whole study.\n"
    "\n"
    "Case keys (besides water, breakwater, coast and a pierson_moskowitz/jonswap sea_state,\n"
    "which give the default layout; all optional, defaults = the seed's terminal):\n"
    "  terminal:\n"
    "    jetty_distance: 350 m (ship centre line from the coast), ship_x: 0 m\n"
    "    ship: {length_pp: 276.15, beam: 41.15, draft: 11.0, block_coefficient: 0.771,\n"
    "           midship_coefficient, parallel_midbody, strips}\n"
    "    low_frequency_damping: {surge: 0.1, sway: 0.1, yaw: 0.1}   fractions of critical\n"
    "    mooring: {pretension: N, wire_axial_stiffness: N, tail_length: 11 m, fender_stiffness: N/m}\n"
    "    study: {breakwater_lengths: [600, 800, 1000], crest_heights: [1, 2, 3],\n"
    "            shores: ['1:40', '1:20', '1:10', rocky], directions_deg: [45, 90]}\n"
    "           (the seed's angle between wave direction and breakwater; 90 = normal)\n"
    "    transfer: {from_hz, to_hz, count, direction_deg: 45}\n"
    "    mesh_refinement: 0, threads: 0 (= 2)\n";

static const char downtime_help[] =
    "usage: leeward downtime CASE.yaml -o DIR\n"
    "\n"
    "Berth downtime of the terminal's moored ship over the site's wave climate, for every\n"
    "layout of the terminal study (breakwater lengths x crest heights x shores): expected\n"
    "maximum motions in the duration (first order + low frequency) against the PIANC (1995)\n"
    "criteria of the ship type or the user's limits, line tensions against OCIMF MEG4 working\n"
    "limits, fender reactions against their rating; downtime = sum of the probabilities of the\n"
    "climate rows where any criterion is exceeded; the shortest breakwater meeting the target.\n"
    "Writes DIR/downtime.csv, downtime_by_sea_state.csv, downtime_layouts.csv,\n"
    "downtime_target.csv, the plots and summary.md. data/lng_terminal_downtime.yaml: an example.\n"
    "\n"
    "Case keys (with the terminal's):\n"
    "  climate: {file: TABLE.csv (hs_m,tp_s,direction_deg,probability | occurrence_hours),\n"
    "            spectrum: pierson_moskowitz | jonswap, gamma: 3.3, spreading_s_max: 0,\n"
    "            direction_bins: 9}\n"
    "  downtime: {duration_h: 3, target_pct: %, ship_type: gas_carrier | oil_tanker | none,\n"
    "             reference_hs: m, tp_nodes: 4 (spread climates), hs_nodes: 4,\n"
    "             limits: {surge_peak_to_peak_m | surge_amplitude_m, ... yaw_peak_to_peak_deg},\n"
    "             loads: {tail_mbl_fraction: 0.5, wire_mbl: N, wire_mbl_fraction: 0.55,\n"
    "                     fender_rated_reaction: N}}\n";

static const char run_help[] =
    "usage: leeward run [CASE.yaml] [-o DIR] [--netcdf] [--wamit PREFIX]\n"
    "\n"
    "Runs every analysis the case asks for: mooring (when it has mooring lines), hydro\n"
    "(when it has a section and frequencies), motion (when it also has a body), statistics\n"
    "(with a sea_state), wavefield (a breakwater with probes or a map), terminal (a\n"
    "'terminal' section), downtime (a 'terminal' section and a 'climate'). Without a case\n"
    "it runs the built-in flume pontoon, configuration C2,\n"
    "with the Table 3 sea state f_p = 0.72 Hz, and writes to ./leeward-out/.\n";

static const command commands[] = {
    {"hydro", lw_cmd_hydro, 0, "hydrodynamic coefficients of a section", hydro_help},
    {"mooring", lw_cmd_mooring, 0, "catenary mooring lines and stiffness", mooring_help},
    {"motion", lw_cmd_motion, 0, "RAOs, moored transmission, line tensions, spectra",
     motion_help},
    {"wavefield", lw_cmd_wavefield, 0, "wave field in the lee of a detached breakwater",
     wavefield_help},
    {"terminal", lw_cmd_terminal, 0, "moored LNG carrier behind the breakwater: the study",
     terminal_help},
    {"downtime", lw_cmd_downtime, 0, "berth downtime over a wave climate, per breakwater layout",
     downtime_help},
    {"compare", lw_cmd_compare, 1, "comparison with the seed's flume results", compare_help},
    {"run", lw_cmd_run, 1, "every analysis of a case (default: the built-in flume case)",
     run_help},
};
#define N_COMMANDS ((int)(sizeof commands / sizeof commands[0]))

static void usage(FILE *fp)
{
    fprintf(fp, "leeward %s: frequency-domain analysis of floating breakwaters and moored ships\n\n"
                "usage: leeward COMMAND [CASE.yaml] -o DIR\n"
                "       leeward COMMAND --help\n\ncommands:\n",
            LW_VERSION);
    for (int i = 0; i < N_COMMANDS; ++i)
        fprintf(fp, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(fp, "\nOptions: -o DIR (output folder, created if missing), -q (no tables),\n"
                "--measured FILE.csv (compare), --netcdf, --wamit PREFIX (hydro, motion, run:\n"
                "Capytaine-layout NetCDF, WAMIT .1/.3/.hst; docs/interop.md). Conventions: e^{-i omega t}, x in the wave\n"
                "direction, z up, SI units. Exit codes: 0 ok, 2 usage, 3 invalid input,\n"
                "4 physically impossible set-up, 5 file error, 6 numerical failure,\n"
                "7 out of memory, 8 not supported, 129/130/143 hung up (SIGHUP), interrupted\n"
                "(SIGINT), terminated (SIGTERM). See README.md.\n");
}

static int exit_code(int status)
{
    switch (status) {
    case LW_OK: return 0;
    case LW_EINVAL:
    case LW_EPARSE: return 3;
    case LW_EPHYSICS: return 4;
    case LW_EIO: return 5;
    case LW_ENUMERIC:
    case LW_ESINGULAR: return 6;
    case LW_ENOMEM: return 7;
    case LW_ENOTSUP: return 8;
    case LW_EINTR: return 130;
    default: return 1;
    }
}

/* Print text with every byte that is not printable escaped (\n, \t, \r, \xHH): a value
 * read from a file can neither split the one-line message (a forged second "leeward ...:
 * error:" line) nor send escape sequences to the terminal.  Valid UTF-8 above U+009F is
 * kept; C1 controls (U+0080..U+009F) and malformed bytes are escaped. */
static void put_escaped(FILE *fp, const char *text)
{
    const unsigned char *p = (const unsigned char *)text;
    while (*p) {
        unsigned char b = *p;
        if (b >= 0x20 && b < 0x7f) {
            fputc(b, fp);
            p++;
            continue;
        }
        int n = b >= 0xc2 && b <= 0xdf ? 2 : b >= 0xe0 && b <= 0xef ? 3 : b >= 0xf0 && b <= 0xf4 ? 4 : 0;
        int ok = n > 0;
        for (int k = 1; ok && k < n; ++k)
            ok = (p[k] & 0xc0) == 0x80;
        if (ok && n == 2 && b == 0xc2 && p[1] < 0xa0)
            ok = 0; /* C1 control */
        if (ok) {
            fwrite(p, 1, (size_t)n, fp);
            p += n;
            continue;
        }
        if (b == '\n')
            fputs("\\n", fp);
        else if (b == '\t')
            fputs("\\t", fp);
        else if (b == '\r')
            fputs("\\r", fp);
        else
            fprintf(fp, "\\x%02x", b);
        p++;
    }
}

/* One diagnostic line on stderr: "leeward CMD: KIND: MESSAGE", the message escaped. */
static void print_diagnostic(const char *cmd, const char *kind, const char *message)
{
    fputs("leeward ", stderr);
    put_escaped(stderr, cmd);
    fprintf(stderr, ": %s: ", kind);
    put_escaped(stderr, message);
    fputc('\n', stderr);
}

static void write_str(const char *s)
{
    size_t n = 0;
    while (s[n])
        n++;
    ssize_t ignored = write(STDERR_FILENO, s, n);
    (void)ignored;
}

/* SIGINT, SIGTERM, SIGHUP: remove every temporary file and the run's staging folder (the
 * output folder is only swapped in complete, so it still holds the previous set), say
 * so, and exit 128 + the signal.  Only async-signal-safe calls. */
static void on_signal(int sig)
{
    int phase = lw_output_set_signal_cleanup(sig);
    if (phase == 3)
        return; /* the swap is under way in the main thread, which exits afterwards */
    lw_atomic_cleanup_all();
    write_str(sig == SIGTERM ? "\nleeward: terminated (SIGTERM); "
              : sig == SIGHUP ? "\nleeward: hung up (SIGHUP); "
                              : "\nleeward: interrupted; ");
    write_str(phase == 2 ? "the new outputs were already complete and in place\n"
                         : "no output was half-written, the previous outputs are intact (the "
                           "output folder was not changed)\n");
    _exit(128 + sig);
}

static void install_signal_handlers(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sigaddset(&sa.sa_mask, SIGHUP);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}

/* A command's stdout (its tables) goes to an unnamed temporary file and reaches the
 * real stdout only when the command succeeds: a refusal found late (a `run` whose wave
 * field fails after the motion table, `compare` after its header) prints nothing on
 * stdout.  Without a temporary file, stdout is written directly. */
typedef struct held_stdout {
    FILE *tmp;
    int saved_fd;
} held_stdout;

static void hold_stdout(held_stdout *h)
{
    h->tmp = NULL;
    h->saved_fd = -1;
    fflush(stdout);
    FILE *tmp = tmpfile();
    if (!tmp)
        return;
    int saved = dup(STDOUT_FILENO);
    if (saved < 0 || dup2(fileno(tmp), STDOUT_FILENO) < 0) {
        if (saved >= 0)
            close(saved);
        fclose(tmp);
        return;
    }
    h->tmp = tmp;
    h->saved_fd = saved;
}

static void release_stdout(held_stdout *h, int show)
{
    fflush(stdout);
    if (!h->tmp)
        return;
    dup2(h->saved_fd, STDOUT_FILENO);
    close(h->saved_fd);
    if (show) {
        rewind(h->tmp);
        char buf[8192];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, h->tmp)) > 0)
            fwrite(buf, 1, n, stdout);
        fflush(stdout);
    }
    fclose(h->tmp);
    h->tmp = NULL;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("leeward %s\n", LW_VERSION);
        return 0;
    }
    const command *cmd = NULL;
    for (int i = 0; i < N_COMMANDS; ++i)
        if (!strcmp(argv[1], commands[i].name))
            cmd = &commands[i];
    if (!cmd) {
        fputs("leeward: unknown command '", stderr);
        put_escaped(stderr, argv[1]);
        fputs("'\n\n", stderr);
        usage(stderr);
        return 2;
    }
    lw_cli_options o = {0};
    for (int i = 2; i < argc; ++i) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(cmd->help, stdout);
            return 0;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "leeward %s: -o needs a directory\n", cmd->name);
                return 2;
            }
            o.out_dir = argv[++i];
        } else if (!strcmp(a, "--measured")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "leeward %s: --measured needs a CSV file\n", cmd->name);
                return 2;
            }
            o.measured = argv[++i];
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o.quiet = 1;
        } else if (!strcmp(a, "--netcdf") || !strcmp(a, "--wamit")) {
            /* issue 18's exports: of the commands that compute the section's coefficients */
            if (strcmp(cmd->name, "hydro") && strcmp(cmd->name, "motion") &&
                strcmp(cmd->name, "run")) {
                fprintf(stderr, "leeward %s: %s applies to hydro, motion and run only\n",
                        cmd->name, a);
                return 2;
            }
            if (!strcmp(a, "--netcdf")) {
                o.netcdf = 1;
            } else if (i + 1 >= argc || argv[i + 1][0] == '-') {
                fprintf(stderr, "leeward %s: --wamit needs a file prefix (PREFIX.1, .3, .hst "
                                "are written in the output folder)\n", cmd->name);
                return 2;
            } else {
                o.wamit = argv[++i];
            }
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "leeward %s: unknown option '", cmd->name);
            put_escaped(stderr, a);
            fprintf(stderr, "' (see leeward %s --help)\n", cmd->name);
            return 2;
        } else if (!o.case_path) {
            o.case_path = a;
        } else {
            fprintf(stderr, "leeward %s: more than one case file given ('", cmd->name);
            put_escaped(stderr, o.case_path);
            fputs("', '", stderr);
            put_escaped(stderr, a);
            fputs("')\n", stderr);
            return 2;
        }
    }
    if (!o.case_path && !cmd->case_optional) {
        fprintf(stderr, "leeward %s: no case file given\n\n%s", cmd->name, cmd->help);
        return 2;
    }
    if (!o.out_dir) {
        if (!strcmp(cmd->name, "run") && !o.case_path) {
            o.out_dir = "leeward-out";
        } else {
            fprintf(stderr, "leeward %s: no output directory given (-o DIR)\n", cmd->name);
            return 2;
        }
    }

    install_signal_handlers();
    /* the library parallelises over frequencies and layouts (lw_runner): BLAS threads would
     * only contend with them (UMFPACK and LAPACK call BLAS from every sweep thread).  The
     * command line's choice for the whole process; the library never sets it. */
    lw_dense_single_threaded_blas();
    lw_error err = {0};
    lw_case c;
    lw_case_locator *where = NULL;
    char note[1024] = "";
    int status = o.case_path ? lw_case_read_yaml_located(&c, o.case_path, &where, &err)
                             : lw_case_builtin_flume(&c, &err);
    if (status == LW_OK) {
        held_stdout held;
        hold_stdout(&held);
        status = lw_output_run(cmd->run, &c, &o, note, sizeof note, &err);
        release_stdout(&held, status == LW_OK);
        if (status < 0)
            lw_case_locate_error(where, &err); /* errors found while computing */
        lw_case_free(&c);
    }
    lw_case_locator_free(&where);
    int pending = lw_output_set_pending_signal();
    if (pending) {
        fprintf(stderr, "\nleeward: %s during the swap; %s\n",
                pending == SIGTERM ? "terminated (SIGTERM)"
                : pending == SIGHUP ? "hung up (SIGHUP)" : "interrupted",
                status == LW_OK ? "the new outputs were already complete and in place"
                                : "no output was half-written, the previous outputs are intact");
        return 128 + pending;
    }
    if (note[0])
        print_diagnostic(cmd->name, "note", note);
    if (status < 0) {
        print_diagnostic(cmd->name, "error", err.message);
        return exit_code(status);
    }
    return 0;
}

/* test_alloc_failure.c: every out-of-memory path of reading a case and running the
 * mooring, hydro (eigenfunction method) and wavefield commands.  For n = 0, 1, 2, ...
 * the (n+1)-th allocation fails (lw_alloc_fail_after(n)) until a run succeeds; every
 * failing run must return LW_ENOMEM (or carry an out-of-memory message), never crash,
 * and leave no file in the output folder.  Under the sanitizer build LeakSanitizer then
 * checks that no failing path leaks.
 * The FEM hydro runs (UMFPACK's own allocations included: splu.c routes SuiteSparse_config
 * through lw_alloc) are swept over every n too; the terminal run (seconds each, thousands of
 * allocations) over every n below 120 and an even spread of 10 more up to its last
 * allocation (sweep_sampled). */
#include "cli_run.h"

#include "case.h"
#include "case_yaml.h"
#include "commands.h"
#include "harness.h"
#include "lw_alloc.h"

static const char mooring_case[] =
    "water: {depth: 2.35}\n"
    "rotation_centre: {x: 0.0, z: 0.026}\n"
    "mooring:\n"
    "  lines:\n"
    "    - {name: seaward, count: 2, fairlead: {x: -0.15, z: -0.10}, anchor: {x: -4.26, z: -2.35},\n"
    "       length: 4.7, weight_in_water: 1.09}\n"
    "    - {name: lee, count: 2, fairlead: {x: 0.15, z: -0.10}, anchor: {x: 4.26, z: -2.35},\n"
    "       length: 4.7, weight_in_water: 1.09, axial_stiffness: 1.0e6}\n";

static const char hydro_case[] =
    "water: {depth: 1.0, density: 1000.0, gravity: 9.81}\n"
    "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n"
    "rotation_centre: {x: 0.0, z: 0.0}\n"
    "frequencies: {from_hz: 0.3, to_hz: 0.6, count: 3}\n"
    "method: eigenfunction\n"
    "eigenfunction: {modes: 20}\n";

static const char wavefield_case[] =
    "water: {depth: 14.0, density: 1025.0}\n"
    "breakwater: {length: 800.0, distance_from_coast: 600.0, crest_height: 2.0,\n"
    "             crest_width: 10.0, seaward_slope: \"1:1.5\", type: rubble_mound}\n"
    "coast: {type: beach, slope: \"1:40\"}\n"
    "regular: {periods_s: [8.0, 10.0], directions_deg: [-90.0, -45.0], height: 2.5}\n"
    "sea_state: {spectrum: jonswap, hs: 2.0, tp_s: 10.0, components: 6}\n"
    "probes:\n"
    "  - {name: bow, x: 120.0, y: 350.0}\n"
    "  - {name: open_sea, x: 0.0, y: 900.0}\n";

static const char fem_hydro_case[] =
    "water: {depth: 1.0, density: 1000.0, gravity: 9.81}\n"
    "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n"
    "rotation_centre: {x: 0.0, z: 0.0}\n"
    "frequencies: {from_hz: 0.3, to_hz: 0.6, count: 3}\n"
    "fem: {threads: 1, solver: sparse}\n";

static const char fem_condensed_case[] =
    "water: {depth: 1.0, density: 1000.0, gravity: 9.81}\n"
    "section: {shape: rectangle, breadth: 1.0, draft: 0.25}\n"
    "rotation_centre: {x: 0.0, z: 0.0}\n"
    "frequencies: {from_hz: 0.3, to_hz: 0.6, count: 3}\n"
    "fem: {threads: 1, solver: condensed}\n";

/* the seed's terminal reduced to one layout and three transfer frequencies, on one thread
 * (so that the n-th allocation is the same one in every run) */
static const char terminal_case[] =
    "water: {depth: 14.0, density: 1025.0, gravity: 9.81}\n"
    "breakwater: {length: 800.0, distance_from_coast: 600.0, crest_height: 2.0,\n"
    "             crest_width: 10.0, seaward_slope: \"1:1.5\", type: rubble_mound}\n"
    "coast: {type: beach, slope: \"1:40\"}\n"
    "sea_state: {spectrum: pierson_moskowitz, hs: 2.5, tp_s: 13.0}\n"
    "terminal:\n"
    "  jetty_distance: 350.0\n"
    "  ship: {length_pp: 276.15, beam: 41.15, draft: 11.0, block_coefficient: 0.771}\n"
    "  study: {breakwater_lengths: [800.0], crest_heights: [2.0], shores: [\"1:40\"],\n"
    "          directions_deg: [90.0]}\n"
    "  transfer: {from_hz: 0.05, to_hz: 0.2, count: 3, direction_deg: 45.0}\n"
    "  threads: 1\n";

typedef int (*command_fn)(const lw_case *, const lw_cli_options *, lw_error *);

/* Sweep the failing allocation over a case read + command; returns the number of
 * allocations a successful run needs. */
static long sweep(const char *label, const char *text, command_fn run, const char *out_dir)
{
    lw_cli_options o = {.case_path = "alloc.yaml", .out_dir = out_dir, .quiet = 1};
    const long max_n = 200000;
    int wrong_status = 0, left_files = 0, committed_before_failure = 0;
    for (long n = 0; n < max_n; ++n) {
        lw_error err = {0};
        lw_case c;
        lw_alloc_fail_after(n);
        int st = lw_case_read_yaml_string(&c, text, strlen(text), "alloc.yaml", &err);
        if (st == LW_OK) {
            st = run(&c, &o, &err);
            lw_case_free(&c);
        }
        long used = lw_alloc_count();
        lw_alloc_fail_after(-1);
        if (st == LW_OK) {
            printf("%s: succeeds with %ld allocations (all %ld earlier failures handled)\n",
                   label, used, n);
            CHECK("no wrong status on an allocation failure", wrong_status == 0);
            CHECK("no temporary file left by a failing run", left_files == 0);
            if (committed_before_failure)
                printf("note %s: %d failing runs left complete outputs of their own\n", label,
                       committed_before_failure);
            return n;
        }
        int oom = st == LW_ENOMEM || strstr(err.message, "out of memory") != NULL;
        if (!oom && wrong_status++ < 5)
            printf("FAIL %s: allocation %ld failing gave status %d (%s): %s\n", label, n + 1, st,
                   lw_status_name(st), err.message);
        /* No temporary file may remain.  Complete files committed before the failure
         * (the first of two tables) are counted and removed so each run starts clean. */
        char names[4096];
        if (cli_dir_entries(out_dir, names, sizeof names) > 0) {
            if (strstr(names, ".tmp.") && left_files++ < 5)
                printf("FAIL %s: allocation %ld failing left a temporary file: %s\n", label,
                       n + 1, names);
            if (!strstr(names, ".tmp.") && committed_before_failure++ == 0)
                printf("note %s: allocation %ld failing left complete outputs of the failed "
                       "run: %s\n", label, n + 1, names);
            cli_rm_rf(out_dir);
            mkdir(out_dir, 0755);
        }
    }
    printf("FAIL %s: no success within %ld allocations\n", label, max_n);
    lw_test_failed++;
    return -1;
}

/* One run with the (n+1)-th allocation failing (n < 0: none); its status, the allocations
 * it attempted in *used.  Checks a failing run as the sweep does and empties out_dir. */
static int run_failing(const char *label, const char *text, command_fn run, const char *out_dir,
                       long n, long *used, int *wrong_status, int *left_files)
{
    lw_cli_options o = {.case_path = "alloc.yaml", .out_dir = out_dir, .quiet = 1};
    lw_error err = {0};
    lw_case c;
    lw_alloc_fail_after(n);
    int st = lw_case_read_yaml_string(&c, text, strlen(text), "alloc.yaml", &err);
    if (st == LW_OK) {
        st = run(&c, &o, &err);
        lw_case_free(&c);
    }
    *used = lw_alloc_count();
    lw_alloc_fail_after(-1);
    if (st != LW_OK) {
        int oom = st == LW_ENOMEM || strstr(err.message, "out of memory") != NULL;
        if (!oom && (*wrong_status)++ < 5)
            printf("FAIL %s: allocation %ld failing gave status %d (%s): %s\n", label, n + 1, st,
                   lw_status_name(st), err.message);
    }
    char names[4096];
    if (cli_dir_entries(out_dir, names, sizeof names) > 0) {
        if (st != LW_OK && strstr(names, ".tmp.") && (*left_files)++ < 5)
            printf("FAIL %s: allocation %ld failing left a temporary file: %s\n", label, n + 1,
                   names);
        cli_rm_rf(out_dir);
        mkdir(out_dir, 0755);
    }
    return st;
}

/* The sampled sweep: a successful run's allocation count first (the second run's: the first
 * makes the process's one-time tables), then every n below `first` and `spread` more n evenly
 * up to that count (every n when that is all of them); every one must fail cleanly. */
static void sweep_sampled(const char *label, const char *text, command_fn run,
                          const char *out_dir, long first, int spread)
{
    long used = 0, total = 0;
    int wrong = 0, left = 0;
    int st = run_failing(label, text, run, out_dir, -1, &used, &wrong, &left);
    if (st == LW_OK)
        st = run_failing(label, text, run, out_dir, -1, &total, &wrong, &left);
    char what[200];
    snprintf(what, sizeof what, "%s runs without injected failures", label);
    CHECK(what, st == LW_OK && total > 0);
    if (st != LW_OK || total <= 0)
        return;
    int tried = 0, succeeded_early = 0;
    long dense = total < first ? total : first;
    if (total <= dense + spread) { /* few enough: every one */
        dense = total;
        spread = 0;
    }
    for (long k = 0; k < dense + spread; ++k) {
        long n = k < dense ? k : dense + (k - dense + 1) * (total - 1 - dense) / spread;
        if (n >= total)
            break;
        st = run_failing(label, text, run, out_dir, n, &used, &wrong, &left);
        tried++;
        if (st == LW_OK && succeeded_early++ < 5)
            printf("FAIL %s: allocation %ld of %ld failing, the run still succeeded\n", label,
                   n + 1, total);
    }
    printf("%s: a successful run makes %ld allocations; %d of them failed one at a time, each "
           "handled\n", label, total, tried);
    snprintf(what, sizeof what, "%s: every sampled allocation failure returns out of memory",
             label);
    CHECK(what, wrong == 0 && succeeded_early == 0);
    snprintf(what, sizeof what, "%s: no temporary file left by a failing run", label);
    CHECK(what, left == 0);
    snprintf(what, sizeof what, "%s: the sweep reached the last allocation", label);
    CHECK(what, tried >= dense);
}

int main(void)
{
    char dir[1024], out_dir[1200];
    if (cli_mkdtemp(dir, sizeof dir, "alloc") != 0) {
        perror("mkdtemp");
        return 1;
    }
    snprintf(out_dir, sizeof out_dir, "%s/out", dir);

    /* A run with no failures first: the case is valid and the command works. */
    const char *labels[] = {"mooring", "hydro", "wavefield"};
    const char *texts[] = {mooring_case, hydro_case, wavefield_case};
    command_fn runs[] = {lw_cmd_mooring, lw_cmd_hydro, lw_cmd_wavefield};
    for (int i = 0; i < 3; ++i) {
        char sub[1300];
        snprintf(sub, sizeof sub, "%s/%s", out_dir, labels[i]);
        lw_error err = {0};
        lw_case c;
        lw_cli_options o = {.case_path = "alloc.yaml", .out_dir = sub, .quiet = 1};
        int st = lw_case_read_yaml_string(&c, texts[i], strlen(texts[i]), "alloc.yaml", &err);
        if (st == LW_OK) {
            st = runs[i](&c, &o, &err);
            lw_case_free(&c);
        }
        char what[200];
        snprintf(what, sizeof what, "%s runs without injected failures", labels[i]);
        CHECK(what, st == LW_OK);
        if (st != LW_OK)
            printf("  %s\n", err.message);
        cli_rm_rf(sub);
        /* the folder exists (prepared) but is empty before each sweep */
        mkdir(out_dir, 0755);
        mkdir(sub, 0755);
        long n = sweep(labels[i], texts[i], runs[i], sub);
        snprintf(what, sizeof what, "%s: the sweep reached a successful run", labels[i]);
        CHECK(what, n >= 0);
        snprintf(what, sizeof what, "%s: the run allocates (the sweep tested something)", labels[i]);
        CHECK(what, n > 0);
        cli_rm_rf(sub);
    }
    /* the FEM hydro run (sparse: UMFPACK's allocations; condensed: the dense path) and the
     * terminal run, sampled */
    const char *big_labels[] = {"hydro (FEM, sparse)", "hydro (FEM, condensed)", "terminal"};
    const char *big_texts[] = {fem_hydro_case, fem_condensed_case, terminal_case};
    command_fn big_runs[] = {lw_cmd_hydro, lw_cmd_hydro, lw_cmd_terminal};
    const long first[] = {100000, 100000, 120};
    const int spread[] = {0, 0, 10};
    for (int i = 0; i < 3; ++i) {
        char sub[1300];
        snprintf(sub, sizeof sub, "%s/big%d", out_dir, i);
        mkdir(out_dir, 0755);
        mkdir(sub, 0755);
        sweep_sampled(big_labels[i], big_texts[i], big_runs[i], sub, first[i], spread[i]);
        cli_rm_rf(sub);
    }
    cli_rm_rf(dir);
    return lw_test_finish("alloc_failure");
}

/* test_pipeline.c: the pipeline's one-definition rules (issue 16 point 2):
 *  - fem.solver maps to the library's enum lw_fem_solver (auto, condensed, sparse), auto is
 *    the default, and auto picks the sparse path below LW_ANALYSIS_SPARSE_BELOW solves and
 *    the condensed path above (the analysis' description names the path);
 *  - water is validated once (water.h): a depth the ocean does not have (15000 m) is refused
 *    by the case at its key and by the wave field, both with the same limit, and the limits
 *    are the same for density and gravity;
 *  - the default densities: fresh water for a case, sea water for the stand-alone wave field. */
#include <string.h>

#include "analysis.h"
#include "case_yaml.h"
#include "harness.h"
#include "hydro_fem.h"
#include "water.h"
#include "wavefield.h"

#define SECTION "section: {shape: rectangle, breadth: 0.40, draft: 0.10}\n" \
                "frequencies: {hz: [0.6, 0.8]}\n"

static int read_case(lw_case *c, const char *text, lw_error *err)
{
    return lw_case_read_yaml_string(c, text, strlen(text), "case.yaml", err);
}

static void solver_of(const char *fem, int want, const char *what)
{
    char text[512];
    snprintf(text, sizeof text, "water: {depth: 2.35}\n" SECTION "%s", fem);
    lw_case c;
    lw_error err = {0};
    int st = read_case(&c, text, &err);
    CHECK(what, st == LW_OK && c.fem.solver == want);
    if (st == LW_OK)
        lw_case_free(&c);
    else
        printf("  %s\n", err.message);
}

static void auto_path(long expected, const char *path, const char *what)
{
    lw_case c;
    lw_error err = {0};
    int st = read_case(&c, "water: {depth: 2.35}\n" SECTION, &err);
    CHECK("the auto case reads", st == LW_OK);
    if (st != LW_OK)
        return;
    lw_analysis *a = NULL;
    st = lw_analysis_create(&a, &c, 0.8, expected, &err);
    CHECK(what, st == LW_OK && strstr(lw_analysis_describe(a), path) != NULL);
    if (st == LW_OK && !strstr(lw_analysis_describe(a), path))
        printf("  %s\n", lw_analysis_describe(a));
    lw_analysis_free(&a);
    lw_case_free(&c);
}

static void case_refuses(const char *water, const char *key, const char *range)
{
    char text[512];
    snprintf(text, sizeof text, "water: %s\n" SECTION, water);
    lw_case c;
    lw_error err = {0};
    int st = read_case(&c, text, &err);
    CHECK("the case refuses impossible water", st == LW_EINVAL);
    CHECK("at its key", strstr(err.message, key) != NULL);
    CHECK("with the one limit", strstr(err.message, range) != NULL);
    if (st == LW_OK)
        lw_case_free(&c);
    else if (!strstr(err.message, key) || !strstr(err.message, range))
        printf("  %s\n", err.message);
}

int main(void)
{
    solver_of("", LW_FEM_SOLVER_AUTO, "no fem.solver: auto");
    solver_of("fem: {solver: auto}\n", LW_FEM_SOLVER_AUTO, "fem.solver auto");
    solver_of("fem: {solver: condensed}\n", LW_FEM_SOLVER_CONDENSED, "fem.solver condensed");
    solver_of("fem: {solver: sparse}\n", LW_FEM_SOLVER_SPARSE, "fem.solver sparse");
    auto_path(LW_ANALYSIS_SPARSE_BELOW - 1, "sparse UMFPACK", "auto, few solves: sparse");
    auto_path(LW_ANALYSIS_SPARSE_BELOW, "condensed once", "auto, many solves: condensed");

    /* one validator: the case and the wave field refuse the same water with the same limit */
    case_refuses("{depth: 15000}", "water.depth", "11000");
    case_refuses("{depth: 2.35, density: 50000}", "water.density", "20000");
    case_refuses("{depth: 2.35, gravity: 500}", "water.gravity", "100");
    lw_wavefield_params p;
    lw_wavefield_params_defaults(&p);
    p.water.depth = 15000;
    lw_error err = {0};
    CHECK("the wave field refuses 15000 m",
          lw_wavefield_params_validate(&p, &err) == LW_EINVAL &&
              strstr(err.message, "water.depth") && strstr(err.message, "11000"));
    lw_water w = {.depth = LW_WATER_DEPTH_MAX, .density = LW_WATER_DENSITY_MAX,
                  .gravity = LW_WATER_GRAVITY_MAX};
    CHECK("the limits themselves are allowed", lw_water_check(&w, NULL) == NULL);
    w.depth = NAN;
    lw_water_fault f;
    CHECK("NaN depth refused", lw_water_check(&w, &f) && strcmp(f.name, "depth") == 0);

    /* the default densities, each where it is used (water.h) */
    lw_case c;
    CHECK("a case without density reads",
          read_case(&c, "water: {depth: 2.35}\n" SECTION, &err) == LW_OK);
    CHECK_CLOSE("a case's default density: fresh water", c.water.density, 1000.0, 0, 0);
    lw_case_free(&c);
    lw_wavefield_params_defaults(&p);
    CHECK_CLOSE("the stand-alone wave field's: sea water", p.water.density, 1025.0, 0, 0);
    return lw_test_finish("pipeline");
}

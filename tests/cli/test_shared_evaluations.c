/* test_shared_evaluations.c: the speed-ups that must not change any result (README
 * "Benchmarks", the default run and compare).  On the flume pontoon (a mesh sized for 1.5 Hz,
 * so the test is quick):
 *  - the analysis' batch (solved on the plan's threads, after a condensation shared over the
 *    threads) gives, bit for bit, what a one-thread plan gives frequency by frequency
 *    (lw_hydro_plan_execute), and its body fields what lw_hydro_plan_execute_field gives;
 *  - asked again, a frequency is taken from the memo (lw_analysis_solved does not grow) and is
 *    the same; a frequency first solved without its field is solved again when the field is
 *    asked for;
 *  - the adaptive spectrum integration with the batch callback gives exactly the m0, error
 *    estimates and evaluation count of the one-by-one path;
 *  - the threaded sweep with fields reports every frequency once to its callback. */
#include <string.h>

#include "analysis.h"
#include "case.h"
#include "dense.h"
#include "harness.h"
#include "hydro_fem.h"
#include "lw_alloc.h"
#include "motion.h"
#include "response.h"

#define NF 23

static int same_point(const lw_hydro_point *a, const lw_hydro_point *b)
{
    return memcmp(a, b, sizeof *a) == 0;
}

static int same_field(const lw_body_field *a, const lw_body_field *b)
{
    size_t np = (size_t)a->n_points;
    return a->n_points == b->n_points &&
           memcmp(a->phi, b->phi, 4 * np * sizeof *a->phi) == 0 &&
           memcmp(a->dphi_ds, b->dphi_ds, 4 * np * sizeof *a->dphi_ds) == 0 &&
           memcmp(a->waterline_phi, b->waterline_phi, sizeof a->waterline_phi) == 0;
}

typedef struct seen {
    int count[NF];
} seen;

static int count_field(void *user, int i, const lw_hydro_point *out, const lw_body_field *f,
                       lw_error *err)
{
    (void)out;
    (void)f;
    (void)err;
    ((seen *)user)->count[i]++; /* each frequency on one thread only: no race */
    return LW_OK;
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice (the CLI's main makes it): threaded sweeps */
    lw_error err = {0};
    lw_case c;
    memset(&c, 0, sizeof c);
    if (lw_case_builtin_flume(&c, &err) != 0) {
        printf("builtin case: %s\n", err.message);
        return 1;
    }
    lw_analysis *a = NULL, *ref = NULL;
    int st = lw_analysis_create(&a, &c, 1.5, 100000, &err);
    /* the reference on one thread: its condensation and every solve sequential */
    lw_case single = c;
    single.fem.threads = 1;
    if (st == LW_OK)
        st = lw_analysis_create(&ref, &single, 1.5, 100000, &err);
    CHECK("two analyses of the same case", st == LW_OK);
    if (st != LW_OK) {
        printf("%s\n", err.message);
        return 1;
    }
    lw_hydro_plan *ref_plan = lw_analysis_plan(ref);
    lw_fem_plan_info ia, ir;
    lw_hydro_plan_info_get(lw_analysis_plan(a), &ia);
    lw_hydro_plan_info_get(ref_plan, &ir);
    printf("threads: %d against %d (kept %d)\n", ia.threads, ir.threads, ia.kept);
    CHECK("the reference plan has one thread", ir.threads == 1);
    double omega[NF];
    for (int i = 0; i < NF; ++i)
        omega[i] = 2 * M_PI * (0.25 + 1.2 * i / (NF - 1));
    lw_hydro_point got[NF], want;

    /* 1. batch (threads) against one-by-one on a separate plan */
    st = lw_analysis_eval_batch(a, omega, NF, got, 0, NULL, NULL, &err);
    CHECK("batch runs", st == LW_OK);
    CHECK("batch solved each frequency once", lw_analysis_solved(a) == NF);
    int same = 1;
    for (int i = 0; i < NF; ++i) {
        lw_hydro_plan_execute(ref_plan, omega[i], &want, &err);
        same &= same_point(&got[i], &want);
    }
    CHECK("threaded batch = single-thread execute, bit for bit", same);

    /* 2. the memo: the same frequencies again cost nothing and are the same */
    lw_hydro_point again[NF];
    st = lw_analysis_eval_batch(a, omega, NF, again, 0, NULL, NULL, &err);
    CHECK("memo: nothing solved again", st == LW_OK && lw_analysis_solved(a) == NF);
    CHECK("memo: the same values", memcmp(got, again, sizeof got) == 0);
    lw_hydro_point one;
    st = lw_analysis_eval_fn(a)(lw_analysis_eval_ctx(a), omega[5], &one, &err);
    CHECK("single evaluation from the memo", st == LW_OK && lw_analysis_solved(a) == NF &&
                                                  same_point(&one, &got[5]));
    st = lw_analysis_eval_fn(a)(lw_analysis_eval_ctx(a), 2 * M_PI * 0.61, &one, &err);
    lw_hydro_plan_execute(ref_plan, 2 * M_PI * 0.61, &want, &err);
    CHECK("a new single frequency is solved", st == LW_OK && lw_analysis_solved(a) == NF + 1 &&
                                                  same_point(&one, &want));

    /* 3. body fields: asked for, the frequencies are solved again (once) with the field */
    lw_body_field *fa = NULL, *fr = NULL;
    st = lw_body_field_create(lw_analysis_plan(a), &fa, &err);
    if (st == LW_OK)
        st = lw_body_field_create(ref_plan, &fr, &err);
    CHECK("body fields", st == LW_OK);
    if (st == LW_OK) {
        st = lw_analysis_eval_batch(a, omega, NF, NULL, 1, NULL, NULL, &err);
        CHECK("fields: solved again once each", st == LW_OK &&
                                                    lw_analysis_solved(a) == 2 * NF + 1);
        int same_f = 1, same_p = 1;
        for (int i = 0; i < NF; ++i) {
            lw_hydro_point hp;
            st = lw_analysis_eval_field(a, omega[i], &hp, fa, &err);
            lw_hydro_plan_execute_field(ref_plan, omega[i], &want, fr, &err);
            same_p &= st == LW_OK && same_point(&hp, &want);
            same_f &= same_field(fa, fr);
        }
        CHECK("fields from the memo = execute_field, bit for bit", same_f);
        CHECK("their hydrodynamics too", same_p);
        CHECK("fields: nothing solved the second time", lw_analysis_solved(a) == 2 * NF + 1);
        /* the threaded sweep with fields calls back once per frequency */
        lw_body_field *fields[64] = {0};
        int nt = lw_hydro_plan_threads(ref_plan), ok = nt >= 1 && nt <= 64;
        for (int t = 0; ok && t < nt; ++t)
            ok = lw_body_field_create(ref_plan, &fields[t], &err) == LW_OK;
        seen s;
        memset(&s, 0, sizeof s);
        lw_hydro_point out[NF];
        if (ok)
            ok = lw_hydro_sweep_fields(ref_plan, omega, NF, out, fields, count_field, &s, NULL,
                                       &err) == LW_OK;
        for (int i = 0; ok && i < NF; ++i)
            ok = s.count[i] == 1 && same_point(&out[i], &got[i]);
        CHECK("sweep with fields: every frequency once, the same values", ok);
        for (int t = 0; t < nt && t < 64; ++t)
            lw_body_field_free(&fields[t]);
    }
    lw_body_field_free(&fa);
    lw_body_field_free(&fr);

    /* 4. the spectrum integration: batch against one by one (fresh analyses each) */
    {
        lw_analysis *x = NULL, *y = NULL;
        st = lw_analysis_create(&x, &c, 1.5, 100000, &err);
        if (st == LW_OK)
            st = lw_analysis_create(&y, &c, 1.5, 100000, &err);
        lw_body body = {.mass = c.body.mass, .cog_x = c.body.cog_x, .cog_z = c.body.cog_z,
                        .roll_inertia = c.body.roll_inertia, .length = c.body.length};
        lw_motion *sys = NULL;
        if (st == LW_OK)
            st = lw_motion_create(&sys, &body, lw_analysis_section(x), &c.water, c.rotation_x,
                                  c.rotation_z, NULL, &err);
        lw_spectrum sp;
        if (st == LW_OK)
            st = lw_spectrum_bretschneider(&sp, 0.045, 0.25, &err); /* band to 1.5 Hz */
        lw_response_result *r1 = NULL, *r2 = NULL;
        lw_response_options o1, o2;
        lw_response_options_default(&o1);
        o1.start_omegas = omega;
        o1.n_start = 8;
        o2 = o1;
        o2.batch = lw_analysis_batch_fn(y);
        o2.batch_ctx = lw_analysis_eval_ctx(y);
        if (st == LW_OK)
            st = lw_response_compute(&r1, sys, &sp, lw_analysis_eval_fn(x),
                                     lw_analysis_eval_ctx(x), &o1, &err);
        if (st == LW_OK)
            st = lw_response_compute(&r2, sys, &sp, lw_analysis_eval_fn(y),
                                     lw_analysis_eval_ctx(y), &o2, &err);
        CHECK("spectrum integration, both paths", st == LW_OK);
        if (st != LW_OK)
            printf("%s\n", err.message);
        if (r1 && r2) {
            CHECK("same evaluation count", r1->n_evaluations == r2->n_evaluations);
            CHECK("same m0, bit for bit", memcmp(r1->m0, r2->m0, sizeof r1->m0) == 0);
            CHECK("same error estimates",
                  memcmp(r1->error_estimate, r2->error_estimate, sizeof r1->error_estimate) == 0);
            CHECK("same samples", r1->n_samples == r2->n_samples &&
                                      memcmp(r1->omega, r2->omega,
                                             r1->n_samples * sizeof *r1->omega) == 0);
            printf("spectrum integration: %ld evaluations, m0 roll %.10g deg^2\n",
                   r1->n_evaluations, r1->m0[LW_RESPONSE_ROLL]);
        }
        lw_response_free(&r1);
        lw_response_free(&r2);
        lw_motion_free(&sys);
        lw_analysis_free(&x);
        lw_analysis_free(&y);
    }
    lw_analysis_free(&a);
    lw_analysis_free(&ref);
    lw_case_free(&c);
    return lw_test_finish("test_shared_evaluations");
}

/* test_hydro_ws.c: the read-only plan with caller-owned workspaces (issue 16, point 3).
 *  - two threads, each with its own workspace, execute different frequencies on one plan at
 *    the same time; every result equals, bit for bit, the sequential execution of the same
 *    frequency (condensed and sparse solvers);
 *  - the plan's bytes are not changed by executing (the plan is read-only);
 *  - the sweep on two threads, with a host's spawn callback, and with caller workspaces gives
 *    the same bits as one thread, and its progress is called once per frequency;
 *  - a workspace of another plan is refused; the runner reports the lowest failing item
 *    whatever the thread timing.
 * Run it under ThreadSanitizer for the data-race check (meson -Db_sanitize=thread). */
#include <pthread.h>
#include <string.h>

#include "dense.h"
#include "fem_test_util.h"
#include "harness.h"
#include "lw_runner.h"

enum { NF = 12 };

typedef struct worker {
    const lw_hydro_plan *plan;
    lw_hydro_ws *ws;
    const double *omega;
    int first, step; /* frequencies first, first + step, ... */
    lw_hydro_point *out;
    int status;
} worker;

static void *run_worker(void *arg)
{
    worker *w = arg;
    lw_error err;
    lw_error_clear(&err);
    for (int i = w->first; i < NF && w->status == 0; i += w->step)
        w->status = lw_hydro_execute(w->plan, w->ws, w->omega[i], &w->out[i], &err);
    return NULL;
}

/* the host's own "threads": here it runs the workers one after the other, which the runner
 * must accept (the contract is only that every worker index runs once) */
static int spawn_calls;
static int sequential_spawn(void *user, int threads, lw_runner_loop_fn loop, void *loop_arg)
{
    (void)user;
    spawn_calls++;
    for (int t = threads - 1; t >= 0; --t)
        loop(loop_arg, t);
    return LW_OK;
}

static long progress_calls;
static void count_progress(void *user, long done, long total)
{
    (void)user;
    (void)done;
    (void)total;
    progress_calls++;
}

static void test_solver(int solver, const char *name)
{
    rect_case c = {.B = 1.0, .T = 0.3, .h = 1.2, .kh_max = 4.0, .solver = solver};
    lw_error err;
    lw_error_clear(&err);
    if (rect_case_build(&c, &err) < 0) {
        CHECK("build", 0);
        printf("  %s\n", err.message);
        return;
    }
    double omega[NF];
    for (int i = 0; i < NF; ++i)
        omega[i] = omega_of_kh(&c, 0.2 + 0.3 * i);
    /* sequential reference, one workspace */
    lw_hydro_point seq[NF], par[NF], sw[NF];
    lw_hydro_ws *ws0 = NULL, *ws1 = NULL;
    CHECK("workspaces", lw_hydro_ws_create(c.plan, &ws0, &err) == 0 &&
                            lw_hydro_ws_create(c.plan, &ws1, &err) == 0);
    int ok = 1;
    for (int i = 0; i < NF; ++i)
        ok &= lw_hydro_execute(c.plan, ws0, omega[i], &seq[i], &err) == 0;
    CHECK("sequential execution", ok);
    lw_fem_timing tm;
    lw_hydro_ws_timing(ws0, &tm);
    CHECK("the workspace counted its frequencies", tm.frequencies == NF);

    /* the plan's bytes before the concurrent run (its arrays are behind pointers the
     * struct holds; the struct itself must not change: no workspace, no timer inside) */
    lw_fem_plan_info before, after;
    lw_hydro_plan_info_get(c.plan, &before);

    /* two threads at once: interleaved frequencies, each thread its own workspace (the
     * second workspace is fresh, the first has already run: state must not leak) */
    memset(par, 0xA5, sizeof par);
    worker w[2] = {{c.plan, ws0, omega, 0, 2, par, 0}, {c.plan, ws1, omega, 1, 2, par, 0}};
    pthread_t tid;
    int started = pthread_create(&tid, NULL, run_worker, &w[1]) == 0;
    run_worker(&w[0]);
    if (started)
        pthread_join(tid, NULL);
    else
        run_worker(&w[1]);
    CHECK("both threads ran", w[0].status == 0 && w[1].status == 0);
    int same = 1;
    for (int i = 0; i < NF; ++i)
        same &= memcmp(&par[i], &seq[i], sizeof par[i]) == 0;
    char what[160];
    snprintf(what, sizeof what, "%s: two concurrent workspaces = sequential, bit for bit", name);
    CHECK(what, same);
    lw_hydro_plan_info_get(c.plan, &after);
    CHECK("the plan's information is unchanged by executing",
          memcmp(&before, &after, sizeof before) == 0);

    /* the sweep: 2 threads with its own workspaces, 2 with the caller's, the host's spawn */
    lw_hydro_sweep_options two = {.threads = 2, .progress = count_progress};
    progress_calls = 0;
    memset(sw, 0x5A, sizeof sw);
    CHECK("sweep on two threads", lw_hydro_sweep(c.plan, omega, NF, sw, &two, &err) == 0);
    same = 1;
    for (int i = 0; i < NF; ++i)
        same &= memcmp(&sw[i], &seq[i], sizeof sw[i]) == 0;
    snprintf(what, sizeof what, "%s: sweep on two threads = sequential, bit for bit", name);
    CHECK(what, same);
    CHECK("progress once per frequency", progress_calls == NF);

    lw_hydro_ws *mine[2] = {ws1, ws0};
    lw_fem_timing swept = {0};
    lw_hydro_sweep_options hosted = {.threads = 2, .spawn = sequential_spawn, .ws = mine,
                                     .timing = &swept};
    memset(sw, 0x5A, sizeof sw);
    spawn_calls = 0;
    CHECK("sweep on the host's threads with the caller's workspaces",
          lw_hydro_sweep(c.plan, omega, NF, sw, &hosted, &err) == 0 && spawn_calls == 1);
    same = 1;
    for (int i = 0; i < NF; ++i)
        same &= memcmp(&sw[i], &seq[i], sizeof sw[i]) == 0;
    CHECK("hosted sweep = sequential, bit for bit", same);
    CHECK("the sweep's timing counts its frequencies", swept.frequencies == NF);

    /* one-shot convenience = workspace execution */
    lw_hydro_point one;
    CHECK("one-shot execute", lw_hydro_plan_execute(c.plan, omega[3], &one, &err) == 0 &&
                                  memcmp(&one, &seq[3], sizeof one) == 0);

    /* a workspace belongs to its plan */
    rect_case d = c;
    d.mesh = NULL;
    d.plan = NULL;
    if (rect_case_build(&d, &err) == 0) {
        CHECK("a workspace of another plan is refused",
              lw_hydro_execute(d.plan, ws0, omega[0], &one, &err) == LW_EINVAL &&
                  strstr(err.message, "another plan"));
        lw_hydro_ws *foreign[2] = {ws0, ws1};
        lw_hydro_sweep_options bad = {.threads = 2, .ws = foreign};
        CHECK("a sweep with another plan's workspaces is refused",
              lw_hydro_sweep(d.plan, omega, NF, sw, &bad, &err) == LW_EINVAL);
    }
    rect_case_free(&d);
    lw_hydro_ws_free(&ws0);
    lw_hydro_ws_free(&ws1);
    CHECK("ws free NULLs", ws0 == NULL && ws1 == NULL);
    rect_case_free(&c);
}

/* runner: items >= 5 fail with their index in the message; the lowest (5) is reported on
 * 1 and 4 threads alike */
static int fail_from_five(void *user, int thread, long item, lw_error *err)
{
    (void)user;
    (void)thread;
    if (item >= 5)
        return lw_fail(err, LW_ENUMERIC, "item %ld failed", item);
    return LW_OK;
}

typedef struct owner_check {
    int owner[64]; /* which worker ran each item */
    int bad;
} owner_check;

static int record_worker(void *user, int thread, long item, lw_error *err)
{
    (void)err;
    owner_check *o = user;
    if (thread < 0 || thread >= 4)
        o->bad = 1;
    o->owner[item] = thread;
    return LW_OK;
}

static void test_runner(void)
{
    for (int threads = 1; threads <= 4; threads *= 4) {
        lw_error err;
        lw_error_clear(&err);
        long failed = -2;
        lw_runner_options ro = {.threads = threads};
        int st = lw_runner_for(40, fail_from_five, NULL, &ro, &failed, &err);
        char what[120];
        snprintf(what, sizeof what, "runner on %d threads: the lowest failing item", threads);
        CHECK(what, st == LW_ENUMERIC && failed == 5 && strcmp(err.message, "item 5 failed") == 0);
    }
    owner_check o;
    memset(&o, 0, sizeof o);
    lw_runner_options ro = {.threads = 4};
    long failed = -2;
    CHECK("runner: every item done, worker indices in range",
          lw_runner_for(64, record_worker, &o, &ro, &failed, NULL) == 0 && !o.bad && failed == -1);
    CHECK("runner: workers never exceed the items", lw_runner_workers(3, &ro) == 3 &&
                                                        lw_runner_workers(100, NULL) == 1);
    CHECK("runner: negative threads refused",
          lw_runner_for(3, record_worker, &o, &(lw_runner_options){.threads = -1}, NULL, NULL) ==
              LW_EINVAL);
}

int main(void)
{
    lw_dense_single_threaded_blas(); /* the host's choice: threads call LAPACK at once */
    test_solver(LW_FEM_SOLVER_CONDENSED, "condensed");
    test_solver(LW_FEM_SOLVER_SPARSE, "sparse");
    test_runner();
    return lw_test_finish("hydro_ws");
}

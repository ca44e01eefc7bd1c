/* lw_runner.h: the one parallel-for of the library (the FEM sweep, the terminal study, the
 * downtime runs).  Items 0..n-1 are handed out one at a time (dynamic scheduling) to
 * `threads` workers; each worker has an index 0..threads-1 so that it uses its own handles
 * (workspaces, scratch), never another worker's.  The first failure stops the handing-out;
 * the error reported is the one of the lowest failing item (whatever the timing), so a
 * failing run says the same thing on 1 or 64 threads.
 * By default the workers are POSIX threads started here (worker 0 is the calling thread);
 * a host with its own threads (an MPI rank's pool, Python's executor) passes spawn, which
 * must run loop(loop_arg, t) once for every t in 0..threads-1, concurrently or not, and
 * return when all have returned. */
#ifndef LW_RUNNER_H
#define LW_RUNNER_H

#include "lw_error.h"
#include "progress.h"

/* Work item `item` on worker `thread`: return a status (negative stops the run; err is the
 * worker's own record). */
typedef int (*lw_runner_item_fn)(void *user, int thread, long item, lw_error *err);

/* The loop a spawn callback runs once per worker index. */
typedef void (*lw_runner_loop_fn)(void *loop_arg, int thread);
/* Run loop(loop_arg, t) for t = 0..threads-1 and return when all are done; return a
 * negative status if the workers could not be started at all (nothing ran). */
typedef int (*lw_runner_spawn_fn)(void *spawn_user, int threads, lw_runner_loop_fn loop,
                                  void *loop_arg);

#define LW_RUNNER_MAX_THREADS 256

typedef struct lw_runner_options {
    int threads;                /* workers; 0 or 1: the calling thread only (the default) */
    lw_progress_fn progress;    /* may be NULL: (progress_user, done, n) after each item,
                                   serialised (never two at once) */
    void *progress_user;
    lw_runner_spawn_fn spawn;   /* may be NULL: POSIX threads */
    void *spawn_user;
} lw_runner_options;

/* Run fn on items 0..n-1 (opt may be NULL: one worker).  Returns LW_OK, or the status of the
 * lowest failing item with its error in *err and its index in *failed (may be NULL; -1 when
 * nothing failed).  Fewer threads than asked are used when n is smaller or a thread cannot
 * be started (the started ones share the work). */
int lw_runner_for(long n, lw_runner_item_fn fn, void *user, const lw_runner_options *opt,
                  long *failed, lw_error *err);

/* The workers lw_runner_for would use for n items with these options (>= 1): the size of
 * per-worker handle arrays. */
int lw_runner_workers(long n, const lw_runner_options *opt);

/* Online processor cores (>= 1): what a command line chooses for "all cores". */
int lw_runner_cores(void);

#endif

/* lw_runner.c: the parallel-for (see lw_runner.h). */
#include "lw_runner.h"

#include <pthread.h>
#include <unistd.h>

typedef struct runner_job {
    long n;
    lw_runner_item_fn fn;
    void *user;
    lw_progress_fn progress;
    void *progress_user;
    pthread_mutex_t lock;
    long next, done, failed;
    int status;
    lw_error first_err;
} runner_job;

static void runner_loop(void *arg, int thread)
{
    runner_job *job = arg;
    lw_error err;
    lw_error_clear(&err);
    for (;;) {
        pthread_mutex_lock(&job->lock);
        long i = job->status < 0 ? job->n : job->next++;
        pthread_mutex_unlock(&job->lock);
        if (i >= job->n)
            break;
        int st = job->fn(job->user, thread, i, &err);
        pthread_mutex_lock(&job->lock);
        if (st < 0 && (job->status >= 0 || i < job->failed)) {
            job->status = st;
            job->failed = i;
            job->first_err = err;
        }
        job->done++;
        if (job->progress)
            job->progress(job->progress_user, job->done, job->n);
        pthread_mutex_unlock(&job->lock);
    }
}

typedef struct thread_arg {
    runner_job *job;
    int thread;
} thread_arg;

static void *thread_main(void *arg_)
{
    thread_arg *arg = arg_;
    runner_loop(arg->job, arg->thread);
    return NULL;
}

int lw_runner_workers(long n, const lw_runner_options *opt)
{
    long nt = opt && opt->threads > 1 ? opt->threads : 1;
    if (nt > LW_RUNNER_MAX_THREADS)
        nt = LW_RUNNER_MAX_THREADS;
    if (nt > n)
        nt = n;
    return nt < 1 ? 1 : (int)nt;
}

int lw_runner_cores(void)
{
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    return nc < 1 ? 1 : (nc > LW_RUNNER_MAX_THREADS ? LW_RUNNER_MAX_THREADS : (int)nc);
}

int lw_runner_for(long n, lw_runner_item_fn fn, void *user, const lw_runner_options *opt,
                  long *failed, lw_error *err)
{
    if (failed)
        *failed = -1;
    if (!fn || n < 0)
        return lw_fail(err, LW_EINVAL, "lw_runner_for: bad argument (n = %ld)", n);
    if (opt && opt->threads < 0)
        return lw_fail(err, LW_EINVAL, "threads %d (must be >= 0)", opt->threads);
    if (n == 0)
        return LW_OK;
    runner_job job = {.n = n, .fn = fn, .user = user, .failed = -1,
                      .progress = opt ? opt->progress : NULL,
                      .progress_user = opt ? opt->progress_user : NULL};
    lw_error_clear(&job.first_err);
    if (pthread_mutex_init(&job.lock, NULL) != 0)
        return lw_fail(err, LW_ENOMEM, "lw_runner_for: cannot create a mutex");
    int nt = lw_runner_workers(n, opt);
    int status = LW_OK;
    if (opt && opt->spawn) {
        status = opt->spawn(opt->spawn_user, nt, runner_loop, &job);
        if (status < 0)
            lw_fail(err, status, "lw_runner_for: the host's spawn callback failed (status %d)",
                    status);
    } else if (nt == 1) {
        runner_loop(&job, 0);
    } else {
        pthread_t tid[LW_RUNNER_MAX_THREADS];
        thread_arg args[LW_RUNNER_MAX_THREADS];
        int started = 1;
        for (int t = 0; t < nt; ++t)
            args[t] = (thread_arg){&job, t};
        for (int t = 1; t < nt; ++t) {
            if (pthread_create(&tid[t], NULL, thread_main, &args[t]) != 0)
                break; /* fewer threads: the ones started share the work */
            started = t + 1;
        }
        runner_loop(&job, 0);
        for (int t = 1; t < started; ++t)
            pthread_join(tid[t], NULL);
    }
    pthread_mutex_destroy(&job.lock);
    if (status < 0)
        return status;
    if (job.status < 0) {
        if (err)
            *err = job.first_err;
        if (failed)
            *failed = job.failed;
        return job.status;
    }
    return LW_OK;
}

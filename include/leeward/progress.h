/* progress.h: a progress line for long runs, on stderr and only when stderr is a
 * terminal (so logs and CI output stay clean).  The CLI owns the one instance;
 * library loops report through a callback (lw_progress_fn) and never print. */
#ifndef LW_PROGRESS_H
#define LW_PROGRESS_H

/* Called by long loops with done/total; user is the caller's context. */
typedef void (*lw_progress_fn)(void *user, long done, long total);

/* The CLI's implementation: user is a const char * label. Thread-safe. */
void lw_progress_tty(void *user, long done, long total);

/* A running count for loops whose total is not known in advance (adaptive integration): prints
 * "label: N" (user is a const char * label) on a terminal; done < 0 ends the line.  Thread-safe.
 * The total argument is ignored (lw_progress_fn signature). */
void lw_progress_count_tty(void *user, long done, long total);

#endif

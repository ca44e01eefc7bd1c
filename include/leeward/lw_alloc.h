/* lw_alloc.h: the one allocator of the library.  Wraps malloc/calloc/realloc so
 * that a test build can make the n-th allocation fail (SQLite-style fault
 * injection) and every out-of-memory path is exercised. */
#ifndef LW_ALLOC_H
#define LW_ALLOC_H

#include <stddef.h>

void *lw_malloc(size_t size);
void *lw_calloc(size_t count, size_t size);
void *lw_realloc(void *ptr, size_t size);
void lw_free(void *ptr);

/* Fault injection: after `n` further successful allocations the next one fails
 * (returns NULL); n < 0 disables (the default).  lw_alloc_count() is the number
 * of allocations attempted since the last lw_alloc_fail_after() call. */
void lw_alloc_fail_after(long n);
long lw_alloc_count(void);

#endif

/* lw_error.h: status codes and the error record every library function fills.
 * Rule (UMFPACK's): 0 is success, a negative value is an error, a positive value is a
 * warning: the result was computed and is usable, but the record's message says what the
 * caller should know (the CLI prints it and goes on).  Callers that only stop on errors test
 * `< 0` (LW_TRY does), never `!= 0`.  The record carries a human message with the bad
 * values, where in leeward it was raised (file, line, function) and, for a value of the case
 * file, the key path it is about (set by the validators, so the case reader can point at the
 * key's file:line:column without reading the message).  Only main() prints. */
#ifndef LW_ERROR_H
#define LW_ERROR_H

enum lw_status {
    LW_OK = 0,
    LW_EINVAL = -1,    /* an argument or case value is out of its allowed range */
    LW_ENOMEM = -2,    /* an allocation failed */
    LW_EIO = -3,       /* a file could not be read or written */
    LW_EPARSE = -4,    /* a case or mesh file is malformed */
    LW_ENUMERIC = -5,  /* a numerical method failed (no convergence, NaN) */
    LW_ESINGULAR = -6, /* a linear system is singular or nearly so */
    LW_EPHYSICS = -7,  /* a physically impossible set-up (draft >= depth, ...) */
    LW_ENOTSUP = -8,   /* a feature not available in this build or for this input */
    LW_EINTR = -9,     /* interrupted by the user (SIGINT) */
    /* warnings (> 0): the outputs are complete and valid within the stated limits */
    LW_WARN_ACCURACY = 1, /* a result is outside the accuracy the model guarantees */
    LW_WARN_RANGE = 2     /* an input is outside the range the model was verified over */
};

/* Whether a status is a warning (> 0; 0 is success, < 0 an error). */
#define LW_IS_WARNING(status) ((status) > 0)

typedef struct lw_error {
    int code;          /* last status recorded, LW_OK when clean */
    char message[1024];
    const char *src_file; /* where in leeward the error was raised */
    int src_line;
    const char *function; /* the function that raised it (__func__), NULL when clean */
    /* the case key path the error is about ("mooring.lines[1].length", as the validator names
     * it), "" when none.  lw_error_prefix clears it (the context it adds becomes the
     * message's subject); a caller whose prefix names a key sets it again (lw_error_set_key) */
    char key[160];
} lw_error;

/* Record an error (printf-style message) and return code.  err may be NULL; key may be NULL
 * (no key). */
int lw_error_set_at(lw_error *err, int code, const char *src_file, int src_line,
                    const char *function, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 7, 8)))
#endif
    ;
#define lw_fail(err, code, ...) \
    lw_error_set_at((err), (code), __FILE__, __LINE__, __func__, (const char *)0, __VA_ARGS__)
/* The same for a value of the case file: key is its path (validators). */
#define lw_fail_key(err, code, key, ...) \
    lw_error_set_at((err), (code), __FILE__, __LINE__, __func__, (key), __VA_ARGS__)

/* Set (or replace) the key of a recorded error; returns its code.  err may be NULL. */
int lw_error_set_key(lw_error *err, const char *key);

/* Prefix an existing message with context ("case.yaml: ..."), keeping the code; the key is
 * cleared (see lw_error.key). */
int lw_error_prefix(lw_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

void lw_error_clear(lw_error *err);
const char *lw_status_name(int code);

/* Propagate a failing status: LW_TRY(expr) returns its status when negative. */
#define LW_TRY(expr)                    \
    do {                                \
        int lw_try_status_ = (expr);    \
        if (lw_try_status_ < 0)         \
            return lw_try_status_;      \
    } while (0)

#endif

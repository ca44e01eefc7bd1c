/* lw_error.h: status codes and the error record every library function fills.
 * Rule (UMFPACK/libCEED style): 0 is success, a negative value is an error; the
 * record carries a human message with the bad values.  Only main() prints. */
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
    LW_EINTR = -9      /* interrupted by the user (SIGINT) */
};

typedef struct lw_error {
    int code;          /* last status recorded, LW_OK when clean */
    char message[1024];
    const char *src_file; /* where in leeward the error was raised */
    int src_line;
} lw_error;

/* Record an error (printf-style message) and return code.  err may be NULL. */
int lw_error_set_at(lw_error *err, int code, const char *src_file, int src_line,
                    const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
#define lw_fail(err, code, ...) lw_error_set_at((err), (code), __FILE__, __LINE__, __VA_ARGS__)

/* Prefix an existing message with context ("case.yaml: ..."), keeping the code. */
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

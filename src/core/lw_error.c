/* lw_error.c: the error record (see lw_error.h). */
#include "lw_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int lw_error_set_at(lw_error *err, int code, const char *src_file, int src_line,
                    const char *function, const char *key, const char *fmt, ...)
{
    if (!err)
        return code;
    err->code = code;
    err->src_file = src_file;
    err->src_line = src_line;
    err->function = function;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return code;
}

int lw_error_prefix(lw_error *err, const char *fmt, ...)
{
    if (!err)
        return LW_OK;
    char prefix[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    /* join by hand: the message may legitimately be cut at the record's size */
    char joined[sizeof err->message];
    size_t np = strlen(prefix), nm = strlen(err->message);
    if (np > sizeof joined - 1)
        np = sizeof joined - 1;
    if (nm > sizeof joined - 1 - np)
        nm = sizeof joined - 1 - np;
    memcpy(joined, prefix, np);
    memcpy(joined + np, err->message, nm);
    joined[np + nm] = '\0';
    memcpy(err->message, joined, sizeof joined);
    err->key[0] = '\0';
    return err->code;
}

int lw_error_set_key(lw_error *err, const char *key)
{
    if (!err)
        return LW_OK;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    return err->code;
}

void lw_error_clear(lw_error *err)
{
    if (!err)
        return;
    err->code = LW_OK;
    err->message[0] = '\0';
    err->src_file = NULL;
    err->src_line = 0;
    err->function = NULL;
    err->key[0] = '\0';
}

const char *lw_status_name(int code)
{
    switch (code) {
    case LW_OK: return "ok";
    case LW_EINVAL: return "invalid input";
    case LW_ENOMEM: return "out of memory";
    case LW_EIO: return "input/output error";
    case LW_EPARSE: return "parse error";
    case LW_ENUMERIC: return "numerical failure";
    case LW_ESINGULAR: return "singular system";
    case LW_EPHYSICS: return "physically impossible set-up";
    case LW_ENOTSUP: return "not supported";
    case LW_EINTR: return "interrupted";
    case LW_WARN_ACCURACY: return "warning: accuracy";
    case LW_WARN_RANGE: return "warning: outside the verified range";
    default: return "unknown error";
    }
}

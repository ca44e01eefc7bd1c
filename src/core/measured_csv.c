/* measured_csv.c: the measured RAO / K_t table (see measured_csv.h). */
#include "measured_csv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "csv_field.h"
#include "input_file.h"
#include "lw_alloc.h"

const char *const lw_measured_names[LW_MEASURED_N_QUANTITIES] = {"rao_sway", "rao_heave",
                                                                 "rao_roll", "Kt", "Kr"};

int lw_measured_parse(lw_measured_table *t, const char *text, size_t length, const char *name,
                      lw_error *err)
{
    memset(t, 0, sizeof *t);
    const char *p = text, *end = text + length;
    /* the header: nothing of it is quoted, it has not been recognised yet */
    const char *eol = memchr(p, '\n', length);
    const char *h_end = eol ? eol : end;
    if (length == 0 || h_end == p)
        return lw_fail(err, LW_EPARSE, "%s:1: empty file or empty first line (expected a header "
                                       "line)", name);
    if (memchr(p, '\0', (size_t)(h_end - p)))
        return lw_fail(err, LW_EPARSE, "%s:1: NUL byte in the header: not a text CSV file", name);
    int col_of[LW_MEASURED_N_QUANTITIES], freq_col = -1, n_cols = 0;
    for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i)
        col_of[i] = -1;
    for (const char *a = p; a <= h_end && n_cols <= LW_MEASURED_MAX_COLUMNS; ++n_cols) {
        const char *b = a;
        while (b < h_end && *b != ',')
            b++;
        const char *ta = a, *tb = b;
        lw_csv_trim(&ta, &tb);
        size_t n = (size_t)(tb - ta);
        if (n == 4 && !memcmp(ta, "f_hz", 4))
            freq_col = n_cols, t->freq_is_nondim = 0;
        else if (n == 11 && !memcmp(ta, "nondim_freq", 11))
            freq_col = n_cols, t->freq_is_nondim = 1;
        for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i)
            if (n == strlen(lw_measured_names[i]) && !memcmp(ta, lw_measured_names[i], n))
                col_of[i] = n_cols;
        a = b + 1;
    }
    if (n_cols > LW_MEASURED_MAX_COLUMNS)
        return lw_fail(err, LW_EPARSE, "%s:1: more than %d columns", name,
                       LW_MEASURED_MAX_COLUMNS);
    int any = 0;
    for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i) {
        t->has[i] = col_of[i] >= 0;
        any |= t->has[i];
    }
    if (freq_col < 0 || !any)
        return lw_fail(err, LW_EPARSE,
                       "%s:1: not a measured table: the header line needs 'f_hz' or "
                       "'nondim_freq' and at least one of rao_sway, rao_heave, rao_roll, Kt, Kr",
                       name);
    /* the rows */
    int cap = 0, line = 1;
    for (p = eol ? eol + 1 : end; p < end; p = eol ? eol + 1 : end) {
        line++;
        eol = memchr(p, '\n', (size_t)(end - p));
        const char *l_end = eol ? eol : end;
        const char *q = p;
        while (q < l_end && (lw_csv_is_blank(*q) || *q == '\r'))
            q++;
        if (q == l_end)
            continue; /* blank line */
        if (t->n_rows == LW_MEASURED_MAX_ROWS) {
            lw_measured_free(t);
            return lw_fail(err, LW_EPARSE, "%s:%d: more than %d rows", name, line,
                           LW_MEASURED_MAX_ROWS);
        }
        if (t->n_rows == cap) {
            int new_cap = cap ? 2 * cap : 64;
            lw_measured_row *r = lw_realloc(t->rows, (size_t)new_cap * sizeof *r);
            if (!r) {
                lw_measured_free(t);
                return lw_fail(err, LW_ENOMEM, "out of memory reading %s", name);
            }
            t->rows = r;
            cap = new_cap;
        }
        lw_measured_row *row = &t->rows[t->n_rows];
        row->line = line;
        row->freq = NAN;
        for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i)
            row->value[i] = NAN;
        int col = 0;
        for (const char *a = p; a <= l_end; ++col) {
            const char *b = a;
            while (b < l_end && *b != ',')
                b++;
            int wanted = col == freq_col;
            for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i)
                wanted |= col == col_of[i];
            if (wanted) {
                double v = NAN;
                int kind = lw_csv_field_number(a, b, &v);
                if (kind < 0) {
                    char tok[128];
                    lw_csv_token_for_message(a, b, tok, sizeof tok);
                    lw_measured_free(t);
                    return lw_fail(err, LW_EPARSE, "%s:%d:%d: '%s' is not a number", name, line,
                                   (int)(a - p) + 1, tok);
                }
                if (col == freq_col)
                    row->freq = v;
                for (int i = 0; i < LW_MEASURED_N_QUANTITIES; ++i)
                    if (col == col_of[i] && kind > 0 && isfinite(v))
                        row->value[i] = v;
            }
            a = b + 1;
        }
        if (!isfinite(row->freq) || row->freq <= 0) {
            lw_measured_free(t);
            return lw_fail(err, LW_EPARSE, "%s:%d: the frequency column (%s) is missing or not "
                                           "a number > 0",
                           name, line, freq_col >= 0 && t->freq_is_nondim ? "nondim_freq" : "f_hz");
        }
        t->n_rows++;
    }
    return LW_OK;
}

static int parse_measured(void *t, const char *text, size_t n, const char *name, lw_error *err)
{
    return lw_measured_parse(t, text, n, name, err);
}

int lw_measured_read(lw_measured_table *t, const char *path, lw_error *err)
{
    memset(t, 0, sizeof *t);
    return lw_input_read_parsed(path, LW_MEASURED_FILE_MAX_BYTES, "measured data", parse_measured,
                                t, err);
}

void lw_measured_free(lw_measured_table *t)
{
    lw_free(t->rows);
    memset(t, 0, sizeof *t);
}

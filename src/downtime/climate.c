/* climate.c: the wave-climate scatter table (see climate.h).  Same safe reading as
 * measured_csv.c, with the same field reader (csv_field.h): bounded file, header recognised
 * before anything of the file is quoted, tokens quoted escaped and cut to 24 characters. */
#include "climate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv_field.h"
#include "input_file.h"
#include "lw_alloc.h"

enum { COL_HS, COL_TP, COL_DIR, COL_PROB, COL_HOURS, N_COLS };
static const char *const col_names[N_COLS] = {"hs_m", "tp_s", "direction_deg", "probability",
                                              "occurrence_hours"};

int lw_climate_parse(lw_climate *c, const char *text, size_t length, const char *name,
                     lw_error *err)
{
    memset(c, 0, sizeof *c);
    snprintf(c->source, sizeof c->source, "%s", name);
    const char *p = text, *end = text + length;
    /* comment lines ('#' first) may precede the header */
    int line = 1;
    while (p < end && *p == '#') {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        if (!nl) {
            p = end;
            break;
        }
        p = nl + 1;
        line++;
    }
    if (p >= end)
        return lw_fail(err, LW_EPARSE, "%s:%d: no header line (expected the header "
                                       "hs_m,tp_s,direction_deg,probability)", name, line);
    const char *eol = memchr(p, '\n', (size_t)(end - p));
    const char *h_end = eol ? eol : end;
    if (h_end == p)
        return lw_fail(err, LW_EPARSE, "%s:%d: empty file or empty header line (expected the "
                                       "header hs_m,tp_s,direction_deg,probability)", name, line);
    if (memchr(p, '\0', (size_t)(h_end - p)))
        return lw_fail(err, LW_EPARSE, "%s:%d: NUL byte in the header: not a text CSV file", name,
                       line);
    const int header_line = line;
    int col_of[N_COLS], n_cols = 0;
    for (int i = 0; i < N_COLS; ++i)
        col_of[i] = -1;
    for (const char *a = p; a <= h_end && n_cols <= LW_CLIMATE_MAX_COLUMNS; ++n_cols) {
        const char *b = a;
        while (b < h_end && *b != ',')
            b++;
        const char *ta = a, *tb = b;
        lw_csv_trim(&ta, &tb);
        size_t n = (size_t)(tb - ta);
        for (int i = 0; i < N_COLS; ++i)
            if (n == strlen(col_names[i]) && !memcmp(ta, col_names[i], n)) {
                if (col_of[i] >= 0)
                    return lw_fail(err, LW_EPARSE, "%s:%d: column '%s' appears twice", name,
                                   header_line, col_names[i]);
                col_of[i] = n_cols;
            }
        a = b + 1;
    }
    if (n_cols > LW_CLIMATE_MAX_COLUMNS)
        return lw_fail(err, LW_EPARSE, "%s:%d: more than %d columns", name, header_line,
                       LW_CLIMATE_MAX_COLUMNS);
    if (col_of[COL_HS] < 0 || col_of[COL_TP] < 0 || col_of[COL_DIR] < 0 ||
        (col_of[COL_PROB] < 0 && col_of[COL_HOURS] < 0))
        return lw_fail(err, LW_EPARSE,
                       "%s:%d: not a wave-climate table: the header line needs hs_m, tp_s, "
                       "direction_deg and probability (or occurrence_hours)", name, header_line);
    if (col_of[COL_PROB] >= 0 && col_of[COL_HOURS] >= 0)
        return lw_fail(err, LW_EPARSE, "%s:%d: give either 'probability' or 'occurrence_hours', "
                                       "not both", name, header_line);
    c->hours = col_of[COL_HOURS] >= 0;
    int weight_col = c->hours ? col_of[COL_HOURS] : col_of[COL_PROB];
    const char *weight_name = c->hours ? "occurrence_hours" : "probability";
    int cap = 0, status = LW_OK;
    for (p = eol ? eol + 1 : end; p < end; p = eol ? eol + 1 : end) {
        line++;
        eol = memchr(p, '\n', (size_t)(end - p));
        const char *l_end = eol ? eol : end;
        const char *q = p;
        while (q < l_end && (lw_csv_is_blank(*q) || *q == '\r'))
            q++;
        if (q == l_end || *q == '#')
            continue; /* blank line or comment */
        if (c->n_rows == LW_CLIMATE_MAX_ROWS) {
            status = lw_fail(err, LW_EPARSE, "%s:%d: more than %d rows", name, line,
                             LW_CLIMATE_MAX_ROWS);
            goto fail;
        }
        if (c->n_rows == cap) {
            int new_cap = cap ? 2 * cap : 64;
            lw_climate_row *r = lw_realloc(c->rows, (size_t)new_cap * sizeof *r);
            if (!r) {
                status = lw_fail(err, LW_ENOMEM, "out of memory reading %s", name);
                goto fail;
            }
            c->rows = r;
            cap = new_cap;
        }
        lw_climate_row *row = &c->rows[c->n_rows];
        double v[N_COLS] = {NAN, NAN, NAN, NAN, NAN};
        int column_at[N_COLS] = {0};
        int col = 0;
        for (const char *a = p; a <= l_end; ++col) {
            const char *b = a;
            while (b < l_end && *b != ',')
                b++;
            for (int i = 0; i < N_COLS; ++i)
                if (col == col_of[i]) {
                    double x = NAN;
                    int kind = lw_csv_field_number(a, b, &x);
                    if (kind > 0 && !isfinite(x))
                        kind = -1; /* nan and inf are not numbers here */
                    column_at[i] = (int)(a - p) + 1;
                    if (kind < 0) {
                        char tok[128];
                        lw_csv_token_for_message(a, b, tok, sizeof tok);
                        status = lw_fail(err, LW_EPARSE, "%s:%d:%d: %s '%s' is not a number",
                                         name, line, column_at[i], col_names[i], tok);
                        goto fail;
                    }
                    if (kind > 0)
                        v[i] = x;
                }
            a = b + 1;
        }
        static const int needed[4] = {COL_HS, COL_TP, COL_DIR, -1};
        for (int k = 0; k < 4; ++k) {
            int i = k < 3 ? needed[k] : (c->hours ? COL_HOURS : COL_PROB);
            if (isnan(v[i])) {
                status = lw_fail(err, LW_EPARSE, "%s:%d: column %s is missing", name, line,
                                 col_names[i]);
                goto fail;
            }
        }
        if (!(v[COL_HS] >= 0 && v[COL_HS] <= 30)) {
            status = lw_fail(err, LW_EINVAL, "%s:%d:%d: hs_m = %g m: must be in [0, 30]", name,
                             line, column_at[COL_HS], v[COL_HS]);
            goto fail;
        }
        if (!(v[COL_TP] >= 1 && v[COL_TP] <= 40)) {
            status = lw_fail(err, LW_EINVAL, "%s:%d:%d: tp_s = %g s: must be in [1, 40]", name,
                             line, column_at[COL_TP], v[COL_TP]);
            goto fail;
        }
        if (!(v[COL_DIR] >= -180 && v[COL_DIR] <= 180)) {
            status = lw_fail(err, LW_EINVAL,
                             "%s:%d:%d: direction_deg = %g: must be in [-180, 180] (plan-view "
                             "direction of travel, -90 = straight at the coast)",
                             name, line, column_at[COL_DIR], v[COL_DIR]);
            goto fail;
        }
        int wi = c->hours ? COL_HOURS : COL_PROB;
        if (!(v[wi] >= 0) || (!c->hours && v[wi] > 1)) {
            status = lw_fail(err, LW_EINVAL, "%s:%d:%d: %s = %g: must be %s", name, line,
                             column_at[wi], weight_name, v[wi], c->hours ? ">= 0" : "in [0, 1]");
            goto fail;
        }
        row->line = line;
        row->hs = v[COL_HS];
        row->tp = v[COL_TP];
        row->direction_deg = v[COL_DIR];
        row->weight = v[wi];
        c->total_weight += v[wi];
        c->n_rows++;
    }
    (void)weight_col;
    if (c->n_rows == 0) {
        status = lw_fail(err, LW_EPARSE, "%s: no data rows after the header", name);
        goto fail;
    }
    if (c->hours) {
        if (!(c->total_weight > 0)) {
            status = lw_fail(err, LW_EINVAL, "%s: the occurrence_hours sum to %g: must be > 0",
                             name, c->total_weight);
            goto fail;
        }
    } else if (!(fabs(c->total_weight - 1.0) <= LW_CLIMATE_SUM_TOLERANCE)) {
        status = lw_fail(err, LW_EINVAL,
                         "%s:%d: the probabilities of the %d rows sum to %.9g: must be 1 within "
                         "%g (or give occurrence_hours, which are normalised)",
                         name, line, c->n_rows, c->total_weight, LW_CLIMATE_SUM_TOLERANCE);
        goto fail;
    }
    for (int i = 0; i < c->n_rows; ++i)
        c->rows[i].probability = c->rows[i].weight / c->total_weight;
    return LW_OK;
fail:
    lw_climate_free(c);
    return status;
}

static int parse_climate(void *c, const char *text, size_t n, const char *name, lw_error *err)
{
    return lw_climate_parse(c, text, n, name, err);
}

int lw_climate_read(lw_climate *c, const char *path, lw_error *err)
{
    memset(c, 0, sizeof *c);
    return lw_input_read_parsed(path, LW_CLIMATE_FILE_MAX_BYTES, "wave-climate table",
                                parse_climate, c, err);
}

void lw_climate_free(lw_climate *c)
{
    if (!c)
        return;
    lw_free(c->rows);
    c->rows = NULL;
    c->n_rows = 0;
}

/* climate.h: the site's wave climate as a scatter table (issue 17, point 1).  A CSV whose
 * header names hs_m, tp_s, direction_deg and exactly one of probability or
 * occurrence_hours (other columns are ignored).  direction_deg is the plan-view direction of
 * travel (docs/conventions.md: from +x, counter-clockwise; -90 = straight at the coast).
 * The whole table is read and checked before anything is computed (the reading style of
 * measured_csv.c, the size limit of input_file.h): probabilities sum to 1 within 1e-6,
 * occurrence hours are normalised by their total, no negative entries, directions inside
 * [-180, 180]; every message names file:line (and :column for a bad token). */
#ifndef LW_CLIMATE_H
#define LW_CLIMATE_H

#include <stddef.h>

#include "lw_error.h"

#define LW_CLIMATE_MAX_ROWS 100000
#define LW_CLIMATE_MAX_COLUMNS 64
#define LW_CLIMATE_FILE_MAX_BYTES ((size_t)16 << 20) /* = measured tables: 16 MiB */
#define LW_CLIMATE_SUM_TOLERANCE 1e-6

typedef struct lw_climate_row {
    int line;              /* 1-based line in the file */
    double hs, tp;         /* m, s */
    double direction_deg;  /* plan-view direction of travel */
    double weight;         /* as written: probability or hours */
    double probability;    /* normalised: sums to 1 */
} lw_climate_row;

typedef struct lw_climate {
    char source[1024];     /* file name for messages */
    int hours;             /* 1: the table gave occurrence_hours (normalised here) */
    double total_weight;   /* sum of the column as written */
    int n_rows;
    lw_climate_row *rows;
} lw_climate;

/* Parse text (length bytes, need not be NUL-terminated); name is used in messages. */
int lw_climate_parse(lw_climate *c, const char *text, size_t length, const char *name,
                     lw_error *err);
/* Read path (a regular file of at most LW_CLIMATE_FILE_MAX_BYTES). */
int lw_climate_read(lw_climate *c, const char *path, lw_error *err);
void lw_climate_free(lw_climate *c);

#endif

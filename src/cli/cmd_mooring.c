/* cmd_mooring.c: `leeward mooring`: static catenary lines and the linearised mooring
 * stiffness; DIR/mooring_lines.csv, DIR/mooring_stiffness.csv and a line table. */
#include <stdio.h>

#include "commands.h"
#include "csv.h"
#include "lw_alloc.h"
#include "mooring.h"
#include "mooring_output.h"
#include "pipeline.h"
#include "summary.h"

int lw_cmd_mooring(const lw_case *c, const lw_cli_options *o, lw_error *err)
{
    return lw_cmd_mooring_offset(c, o, NULL, err);
}

int lw_cmd_mooring_offset(const lw_case *c, const lw_cli_options *o,
                          const lw_mooring_offset_state *os, lw_error *err)
{
    lw_mooring *m = NULL;
    LW_TRY(lw_output_dir_prepare(o->out_dir, err));
    LW_TRY(lw_mooring_from_case(c, &m, err));
    int st = lw_mooring_write_csv_offset(m, os, o->out_dir, err);
    /* a line over its breaking load is a warning -q does not hide (also in the CSV) */
    for (int i = 0; st == LW_OK && i < lw_mooring_n_lines(m); ++i) {
        double use = lw_mooring_line_utilisation(m, i);
        if (use > 1.0)
            fprintf(stderr,
                    "leeward: warning: line '%s': static tension %.6g N exceeds its breaking "
                    "load %.6g N (utilisation %.3f)\n",
                    c->lines[i].name, lw_mooring_line(m, i)->tension_fairlead,
                    c->lines[i].breaking_load, use);
    }
    if (st == LW_OK && !o->quiet) {
        char table[16384];
        lw_mooring_format_table(m, table, sizeof table);
        printf("leeward mooring: %s\n%s", c->source, table);
        printf("wrote %s/mooring_lines.csv, %s/mooring_stiffness.csv and summary.md\n",
               LW_SHOWN_DIR(o), LW_SHOWN_DIR(o));
    }
    if (st == LW_OK) {
        lw_summary own, *s = o->summary;
        if (!s) {
            lw_summary_init(&own, "mooring", c);
            s = &own;
        }
        double K[3][3];
        lw_mooring_stiffness(m, K);
        lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                       "- mooring stiffness (whole structure): K_11 %.4g N/m, K_22 %.4g N/m, "
                       "K_33 %.4g N m/rad",
                       K[0][0], K[1][1], K[2][2]);
        for (int i = 0; i < lw_mooring_n_lines(m); ++i) {
            const lw_line_spec *spec = lw_mooring_line_spec(m, i);
            const lw_line_state *ls = lw_mooring_line(m, i);
            lw_summary_add(s, LW_SUMMARY_SIGNIFICANT,
                           "- line `%s` (%d lines): fairlead tension %.4g N (H %.4g N, V %.4g "
                           "N), %.4g m lying on the bed",
                           spec->name, spec->count, ls->tension_fairlead, ls->H, ls->V,
                           ls->grounded_length);
        }
        lw_summary_file(s, o->out_dir, "mooring_lines.csv");
        lw_summary_file(s, o->out_dir, "mooring_stiffness.csv");
        if (s == &own) {
            st = lw_summary_write(s, o->out_dir, err);
            lw_summary_free(s);
        }
    }
    lw_mooring_free(&m);
    return st;
}

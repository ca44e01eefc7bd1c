/* downtime_output.c: the downtime tables (README.md, "Output files") and the plot scripts. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "csv.h"
#include "downtime.h"
#include "text_buf.h"

#define TRY_ROW(expr)              \
    do {                           \
        if ((expr) < 0)            \
            goto io_fail;          \
    } while (0)

static int write_summary_table(const char *dir, const lw_downtime_params *dp,
                               const lw_downtime_result *r, lw_error *err)
{
    lw_csv *csv = NULL;
    LW_TRY(lw_csv_open(&csv, dir, "downtime.csv",
                       "layout,criterion,quantity,limit,unit,exceedance_pct,breakwater_length,"
                       "crest_height,shore,source,flags",
                       err));
    for (int l = 0; l < r->n_layouts; ++l) {
        const lw_dt_layout *L = &r->layouts[l];
        char id[96], shore[32];
        lw_dt_layout_id(L, id, sizeof id);
        lw_terminal_shore_name(&L->shore, shore, sizeof shore);
        for (int c = 0; c <= LW_DT_MAX_CRITERIA; ++c) {
            int any = c == LW_DT_MAX_CRITERIA;
            if (!any && !r->criteria.used[c])
                continue;
            TRY_ROW(lw_csv_str(csv, id));
            TRY_ROW(lw_csv_str(csv, any ? "any" : lw_dt_criterion_names[c]));
            TRY_ROW(lw_csv_str(csv, any ? "downtime: percentage of time with any criterion "
                                          "exceeded"
                                        : r->criteria.quantity[c]));
            TRY_ROW(lw_csv_num(csv, any ? (dp->has_target ? dp->target_pct : NAN)
                                        : r->criteria.limit[c]));
            TRY_ROW(lw_csv_str(csv, any ? "%" : r->criteria.unit[c]));
            TRY_ROW(lw_csv_num(csv, any ? L->downtime_pct : L->exceedance_pct[c]));
            TRY_ROW(lw_csv_num(csv, L->length));
            TRY_ROW(lw_csv_num(csv, L->crest));
            TRY_ROW(lw_csv_str(csv, shore));
            TRY_ROW(lw_csv_str(csv, any ? (dp->has_target ? "downtime.target_pct"
                                                          : "no downtime.target_pct given")
                                        : r->criteria.source[c]));
            TRY_ROW(lw_csv_int(csv, (long)L->flags));
            TRY_ROW(lw_csv_end_row(csv));
        }
    }
    return lw_csv_commit(&csv, err);
io_fail:
    lw_csv_abort(&csv);
    return lw_fail(err, LW_EIO, "%s/downtime.csv: write failed", dir);
}

static int write_by_sea_state(const char *dir, const lw_climate *climate,
                              const lw_downtime_result *r, lw_error *err)
{
    char header[2048];
    size_t n = (size_t)snprintf(header, sizeof header,
                                "layout,line,hs_m,tp_s,direction_deg,probability,governing,"
                                "governing_ratio,motion_ratio,load_ratio,exceeded");
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
        n += (size_t)snprintf(header + n, sizeof header - n, ",%s_sig", lw_dt_motion_names[m]);
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
        n += (size_t)snprintf(header + n, sizeof header - n, ",%s_max", lw_dt_motion_names[m]);
    for (int c = 0; c < LW_DT_MAX_CRITERIA; ++c)
        n += (size_t)snprintf(header + n, sizeof header - n, ",ratio_%s", lw_dt_criterion_names[c]);
    snprintf(header + n, sizeof header - n,
             ",tension_sig,tension_max,fender_sig,fender_max,contact_loss_probability"
             ",tension_sd,fender_sd,load_statistics");
    lw_csv *csv = NULL;
    LW_TRY(lw_csv_open(&csv, dir, "downtime_by_sea_state.csv", header, err));
    for (int l = 0; l < r->n_layouts; ++l) {
        char id[96];
        lw_dt_layout_id(&r->layouts[l], id, sizeof id);
        for (int i = 0; i < r->n_rows; ++i) {
            const lw_climate_row *row = &climate->rows[i];
            const lw_dt_row_result *o = &r->rows[(size_t)l * r->n_rows + i];
            double motion = NAN, load = NAN;
            for (int c = 0; c < LW_DT_MAX_CRITERIA; ++c) {
                if (!r->criteria.used[c])
                    continue;
                double *dst = c < LW_DT_N_MOTIONS ? &motion : &load;
                if (isnan(*dst) || o->ratio[c] > *dst)
                    *dst = o->ratio[c];
            }
            TRY_ROW(lw_csv_str(csv, id));
            TRY_ROW(lw_csv_int(csv, row->line));
            TRY_ROW(lw_csv_num(csv, row->hs));
            TRY_ROW(lw_csv_num(csv, row->tp));
            TRY_ROW(lw_csv_num(csv, row->direction_deg));
            TRY_ROW(lw_csv_num(csv, row->probability));
            TRY_ROW(lw_csv_str(csv, o->governing >= 0 ? lw_dt_criterion_names[o->governing] : "none"));
            TRY_ROW(lw_csv_num(csv, o->governing >= 0 ? o->ratio[o->governing] : NAN));
            TRY_ROW(lw_csv_num(csv, motion));
            TRY_ROW(lw_csv_num(csv, load));
            TRY_ROW(lw_csv_int(csv, o->exceeded));
            for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
                TRY_ROW(lw_csv_num(csv, o->sig[m]));
            for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
                TRY_ROW(lw_csv_num(csv, o->max[m]));
            for (int c = 0; c < LW_DT_MAX_CRITERIA; ++c)
                TRY_ROW(lw_csv_num(csv, o->ratio[c]));
            TRY_ROW(lw_csv_num(csv, o->tension_sig));
            TRY_ROW(lw_csv_num(csv, o->tension_max));
            TRY_ROW(lw_csv_num(csv, o->fender_sig));
            TRY_ROW(lw_csv_num(csv, o->fender_max));
            TRY_ROW(lw_csv_num(csv, o->contact_loss));
            TRY_ROW(lw_csv_num(csv, o->tension_sd));
            TRY_ROW(lw_csv_num(csv, o->fender_sd));
            TRY_ROW(lw_csv_str(csv, o->loads_bound ? "bound" : "response"));
            TRY_ROW(lw_csv_end_row(csv));
        }
    }
    return lw_csv_commit(&csv, err);
io_fail:
    lw_csv_abort(&csv);
    return lw_fail(err, LW_EIO, "%s/downtime_by_sea_state.csv: write failed", dir);
}

static int write_layouts(const char *dir, const lw_downtime_params *dp,
                         const lw_downtime_result *r, lw_error *err)
{
    lw_csv *csv = NULL;
    LW_TRY(lw_csv_open(&csv, dir, "downtime_layouts.csv",
                       "breakwater_length,crest_height,shore,downtime_pct,target_pct,meets_target",
                       err));
    for (int l = 0; l < r->n_layouts; ++l) {
        const lw_dt_layout *L = &r->layouts[l];
        char shore[32];
        lw_terminal_shore_name(&L->shore, shore, sizeof shore);
        TRY_ROW(lw_csv_num(csv, L->length));
        TRY_ROW(lw_csv_num(csv, L->crest));
        TRY_ROW(lw_csv_str(csv, shore));
        TRY_ROW(lw_csv_num(csv, L->downtime_pct));
        TRY_ROW(lw_csv_num(csv, dp->has_target ? dp->target_pct : NAN));
        if (dp->has_target)
            TRY_ROW(lw_csv_int(csv, L->downtime_pct <= dp->target_pct));
        else
            TRY_ROW(lw_csv_str(csv, ""));
        TRY_ROW(lw_csv_end_row(csv));
    }
    LW_TRY(lw_csv_commit(&csv, err));
    if (!dp->has_target)
        return LW_OK;
    /* per shore: the shortest breakwater, then the lowest crest, meeting the target */
    LW_TRY(lw_csv_open(&csv, dir, "downtime_target.csv",
                       "shore,target_pct,breakwater_length,crest_height,downtime_pct,met", err));
    for (int l = 0; l < r->n_layouts; ++l) {
        const lw_dt_layout *L = &r->layouts[l];
        if (!lw_dt_first_of_shore(r, l))
            continue;
        int best = lw_dt_target_layout(r, dp->target_pct, &L->shore);
        char shore[32];
        lw_terminal_shore_name(&L->shore, shore, sizeof shore);
        TRY_ROW(lw_csv_str(csv, shore));
        TRY_ROW(lw_csv_num(csv, dp->target_pct));
        TRY_ROW(lw_csv_num(csv, best >= 0 ? r->layouts[best].length : NAN));
        TRY_ROW(lw_csv_num(csv, best >= 0 ? r->layouts[best].crest : NAN));
        TRY_ROW(lw_csv_num(csv, best >= 0 ? r->layouts[best].downtime_pct : NAN));
        TRY_ROW(lw_csv_int(csv, best >= 0));
        TRY_ROW(lw_csv_end_row(csv));
    }
    return lw_csv_commit(&csv, err);
io_fail:
    lw_csv_abort(&csv);
    return lw_fail(err, LW_EIO, "%s: write of the layout tables failed", dir);
}

int lw_downtime_write(const char *dir, const lw_terminal_params *tp, const lw_downtime_params *dp,
                      const lw_climate *climate, const lw_downtime_result *r, lw_error *err)
{
    (void)tp;
    LW_TRY(write_summary_table(dir, dp, r, err));
    LW_TRY(write_by_sea_state(dir, climate, r, err));
    return write_layouts(dir, dp, r, err);
}

/* ---- plots ---- */
int lw_downtime_plot_script(int which, const lw_terminal_params *tp, const lw_downtime_params *dp,
                            char *name, int name_size, char *script, int script_size,
                            lw_error *err)
{
    if (which < 0 || which >= LW_DT_N_PLOTS)
        return lw_fail(err, LW_EINVAL, "downtime plot %d: must be in [0, %d]", which,
                       LW_DT_N_PLOTS - 1);
    /* the shore held fixed: the case's coast when the study lists it, else the first */
    lw_terminal_shore shore_ref = tp->shores[0];
    for (int i = 0; i < tp->n_shores; ++i)
        if (tp->shores[i].rocky == tp->shore.rocky &&
            (tp->shore.rocky || tp->shores[i].slope == tp->shore.slope))
            shore_ref = tp->shores[i];
    char shore[32];
    lw_terminal_shore_name(&shore_ref, shore, sizeof shore);
    lw_text_buf b = {script, (size_t)script_size, 0, 0};
    int vs_length = which == 0;
    snprintf(name, (size_t)name_size, vs_length ? "downtime_vs_length" : "downtime_vs_crest");
    /* downtime_layouts.csv: 1 L_b, 2 R_c, 3 shore, 4 downtime %; numbers as written (%.10g) */
    lw_text_add(&b, "set datafile separator ','\nset grid\nset key noenhanced outside right top\n"
            "set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n"
            "set ylabel 'downtime (%% of time)'\n");
    if (vs_length)
        lw_text_add(&b, "set title noenhanced 'Berth downtime against L_b, shore %s'\nset xlabel 'L_b (m)'\n"
                "f(c)=(strcol(3) eq '%s' && $2==c) ? $4 : 1/0\n",
            shore, shore);
    else
        lw_text_add(&b, "set title noenhanced 'Berth downtime against R_c, shore %s'\nset xlabel 'R_c (m)'\n"
                "f(c)=(strcol(3) eq '%s' && $1==c) ? $4 : 1/0\n",
            shore, shore);
    lw_text_add(&b, "plot");
    int n = vs_length ? tp->n_crests : tp->n_lengths;
    for (int k = 0; k < n; ++k) {
        double v = vs_length ? tp->crests[k] : tp->lengths[k];
        lw_text_add(&b, "%s 'downtime_layouts.csv' u %d:(f(%.10g)) smooth unique w lp lw 2 pt 7 t '%s %.10g m'",
            k ? "," : "", vs_length ? 1 : 2, v, vs_length ? "R_c" : "L_b", v);
    }
    if (dp->has_target)
        lw_text_add(&b, ", %.10g w l dt 2 lw 2 lc rgb 'red' t 'target %.10g %%'", dp->target_pct,
            dp->target_pct);
    lw_text_add(&b, "\n");
    if (b.overflow)
        return lw_fail(err, LW_EINVAL, "downtime plot %d: script buffer of %d bytes too small",
                       which, script_size);
    return LW_OK;
}

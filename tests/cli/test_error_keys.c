/* test_error_keys.c: the structured error record (issue 16, point 4).
 *  - a validator's error carries its key path and function, and the case reader points at
 *    the key from err->key alone: a record whose message names no key (or another key) is
 *    located at err->key's file:line:column, and a message that merely starts with a key but
 *    has no key field is left alone (the message is never re-parsed);
 *  - lw_error_prefix clears the key, lw_error_set_key sets it;
 *  - a floating breakwater passes case validation without a placeholder transmission (the
 *    check is deferred) and is still refused by the wave field's own validation;
 *  - warnings are positive and LW_TRY does not stop on them. */
#include "cli_run.h"

#include "case.h"
#include "case_yaml.h"
#include "harness.h"
#include "wavefield.h"

static const char case_text[] =
    "water: {depth: 14.0, density: 1025.0}\n"
    "breakwater: {length: 800.0, distance_from_coast: 600.0, crest_height: 2.0,\n"
    "             crest_width: 10.0, seaward_slope: \"1:1.5\", type: rubble_mound}\n"
    "coast: {type: beach, slope: \"1:40\"}\n"
    "regular: {periods_s: [8.0], directions_deg: [-90.0], height: 2.5}\n";

static int warns_then_continues(int *after)
{
    LW_TRY(LW_WARN_RANGE); /* a warning: no early return */
    *after = 1;
    return LW_OK;
}

int main(void)
{
    char dir[1024], path[1200];
    if (cli_mkdtemp(dir, sizeof dir, "errkeys") != 0)
        return 1;
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    cli_write_file(path, case_text, strlen(case_text));
    lw_case c;
    lw_case_locator *loc = NULL;
    lw_error err;
    lw_error_clear(&err);
    int st = lw_case_read_yaml_located(&c, path, &loc, &err);
    CHECK("the case reads", st == LW_OK);
    if (st != LW_OK) {
        printf("  %s\n", err.message);
        return lw_test_finish("error_keys");
    }

    /* 1. located from the key field: "breakwater" is on line 2, "length" at column 14 (1-based) */
    char want[1400];
    lw_fail_key(&err, LW_EINVAL, "breakwater.length", "no key written here");
    CHECK("lw_fail_key records the key", strcmp(err.key, "breakwater.length") == 0);
    CHECK("lw_fail records the function", err.function && strcmp(err.function, "main") == 0);
    lw_case_error_at_key(loc, &err);
    snprintf(want, sizeof want, "%s:2:14: no key written here", path);
    CHECK("lw_case_error_at_key points at err->key, not at the message", strcmp(err.message, want) == 0);
    if (strcmp(err.message, want) != 0)
        printf("  got '%s'\n  want '%s'\n", err.message, want);

    /* 2. a message that starts with another key: the key field wins */
    lw_fail_key(&err, LW_EINVAL, "water.density", "water.depth = 3 m: the message's own key");
    lw_case_locate_error(loc, &err);
    snprintf(want, sizeof want, "%s:1:22: water.depth = 3 m: the message's own key", path);
    CHECK("lw_case_locate_error uses err->key", strcmp(err.message, want) == 0);
    if (strcmp(err.message, want) != 0)
        printf("  got '%s'\n  want '%s'\n", err.message, want);

    /* 3. no key field: not located, whatever the message says */
    lw_fail(&err, LW_EINVAL, "water.depth = 3 m: looks like a key");
    lw_case_locate_error(loc, &err);
    CHECK("no key: the message is not parsed for one",
          strcmp(err.message, "water.depth = 3 m: looks like a key") == 0);

    /* 4. the wave field's validator sets its key and function */
    lw_wavefield_params p;
    lw_case_wavefield_params(&c, &p);
    p.breakwater.length = -1.0;
    lw_error_clear(&err);
    CHECK("bad breakwater length refused", lw_wavefield_params_validate(&p, &err) == LW_EINVAL);
    CHECK("the validator's key", strcmp(err.key, "breakwater.length") == 0);
    CHECK("the validator's function", err.function && strcmp(err.function, "check_breakwater") == 0);
    p.breakwater.length = 800.0;
    const double *periods = p.regular.periods_s;
    const double short_period[1] = {0.1};
    p.regular.periods_s = short_period;
    CHECK("bad period refused", lw_wavefield_params_validate(&p, &err) == LW_EINVAL &&
                                    strcmp(err.key, "regular.periods_s[0]") == 0);
    p.regular.periods_s = periods;

    /* 5. a floating breakwater without its T(omega): deferred in case validation only */
    p.breakwater.type = LW_BREAKWATER_FLOATING;
    p.breakwater.floating_transmission = NULL;
    lw_error_clear(&err);
    CHECK("deferred transmission accepted",
          lw_wavefield_params_check(&p, LW_WF_CHECK_DEFER_TRANSMISSION, &err) == LW_OK);
    CHECK("without the deferral it is refused",
          lw_wavefield_params_validate(&p, &err) == LW_EINVAL &&
              strcmp(err.key, "breakwater.type") == 0);

    /* 6. prefix clears, set_key sets */
    lw_error_prefix(&err, "context: ");
    CHECK("a prefix clears the key", err.key[0] == '\0' && err.code == LW_EINVAL);
    CHECK("set_key returns the code", lw_error_set_key(&err, "coast.slope") == LW_EINVAL &&
                                          strcmp(err.key, "coast.slope") == 0);
    lw_error_clear(&err);
    CHECK("clear empties key and function", err.key[0] == '\0' && err.function == NULL);

    /* 7. warnings */
    int after = 0;
    CHECK("LW_TRY passes a warning on", warns_then_continues(&after) == LW_OK && after == 1);
    CHECK("warnings are positive", LW_IS_WARNING(LW_WARN_ACCURACY) && LW_IS_WARNING(LW_WARN_RANGE) &&
                                       !LW_IS_WARNING(LW_OK) && !LW_IS_WARNING(LW_EINVAL));
    CHECK("warnings have names", strcmp(lw_status_name(LW_WARN_RANGE), "unknown error") != 0 &&
                                     strcmp(lw_status_name(LW_WARN_ACCURACY), "unknown error") != 0);

    lw_case_locator_free(&loc);
    lw_case_free(&c);
    cli_rm_rf(dir);
    return lw_test_finish("error_keys");
}

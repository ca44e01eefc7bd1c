/* case_yaml.h: read a YAML case file into an lw_case (the only module that sees
 * libcyaml and libyaml).  Errors carry file:line:column, the key and the allowed
 * range or values. */
#ifndef LW_CASE_YAML_H
#define LW_CASE_YAML_H

#include "case.h"

/* Read and validate; on error *c is left freed (lw_case_free) and err says why. */
int lw_case_read_yaml(lw_case *c, const char *path, lw_error *err);
/* The same, keeping where each key was found (*loc, free with lw_case_locator_free), so
 * errors found while computing can be pointed at their key (lw_case_locate_error). */
int lw_case_read_yaml_located(lw_case *c, const char *path, lw_case_locator **loc,
                              lw_error *err);
void lw_case_locator_free(lw_case_locator **loc);
/* A message that starts with a key of the file ("sea_state.fp_hz = 4.5 Hz: ...",
 * "body.centre_of_gravity.z: ...") gets that key's file:line:column in front; other
 * messages (and those already located) are left as they are.  Returns err->code. */
int lw_case_locate_error(const lw_case_locator *loc, lw_error *err);

/* The same from a string in memory (tests, fuzzing); name is used in messages. */
int lw_case_read_yaml_string(lw_case *c, const char *text, size_t length, const char *name,
                             lw_error *err);

#endif

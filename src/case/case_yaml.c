/* case_yaml.c: YAML case files -> lw_case (see case_yaml.h).
 *
 * Two passes over the text:
 *  1. libyaml events build the locator: every key's dotted path with its line and
 *     column (and syntax errors are reported at libyaml's own mark);
 *  2. libcyaml loads the document into "raw" structs with a schema: unknown keys,
 *     missing required keys, duplicate keys and wrong types are refused there.  Its
 *     log (message + backtrace of mapping fields) is captured and turned into one
 *     "file:line:column: key 'a.b': problem" message.
 * The raw structs are then converted into the typed lw_case (defaults for absent
 * optional keys) and validated with the locator, so range errors point at the key. */
#include "case_yaml.h"

#include <cyaml/cyaml.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "hydro_fem.h" /* enum lw_fem_solver */

#include "case_schema.h"
#include "input_file.h"
#include "lw_alloc.h"

/* ---------------------------------------------------------------- locator */

/* Compact: the dotted paths live one after the other in one text buffer; a key costs
 * 12 bytes plus its path (a case of LW_CASE_FILE_MAX_BYTES stays in tens of MB). */
typedef struct key_location {
    uint32_t path_offset; /* into lw_case_locator.paths */
    int line, column;     /* 1-based */
} key_location;

struct lw_case_locator {
    char file[1024];
    int n, cap;
    key_location *keys;
    char *paths;
    size_t paths_len, paths_cap;
    int root_kind; /* the document's top node: 0 none, else a yaml_event_type_t start event */
};

static const char *key_path(const lw_case_locator *loc, int i)
{
    return loc->paths + loc->keys[i].path_offset;
}

static void locator_free(lw_case_locator *loc)
{
    lw_free(loc->keys);
    lw_free(loc->paths);
    loc->keys = NULL;
    loc->paths = NULL;
}

/* ---------------------------------------------------------------- number tokens
 *
 * libcyaml converts numbers with strtod/strtoll and ignores what follows the number
 * ("3 ft" loads as 3, "1,5" as 1, "150_500e-3" as 150, "0o17" as 0), so pass 1 checks
 * the text of every scalar that the schema types as a number:
 *  - a real number is one YAML 1.2 core-schema decimal token:
 *      [-+]? ( [0-9]+ ( . [0-9]* )? | . [0-9]+ ) ( [eE] [-+]? [0-9]+ )?
 *    so "+5", "5.", ".5", "1e3", "-2.5E-3" are accepted; hexadecimal, octal, "_"
 *    separators, decimal commas, units and any other text are refused, and so are
 *    NaN and infinity in any spelling (".nan", "inf", ...) and values beyond ±1.8e308;
 *  - a whole number is decimal digits with an optional sign and no leading zero
 *    (strtoll base 0 would read "010" as octal 8): no fraction, no exponent. */

/* Length of the longest prefix of text that is a decimal number token (0: none). */
static size_t decimal_number_length(const char *text)
{
    const char *p = text;
    if (*p == '+' || *p == '-')
        p++;
    size_t int_digits = strspn(p, "0123456789");
    p += int_digits;
    size_t frac_digits = 0;
    if (*p == '.') {
        frac_digits = strspn(p + 1, "0123456789");
        if (int_digits == 0 && frac_digits == 0)
            return 0;
        p += 1 + frac_digits;
    }
    if (int_digits == 0 && frac_digits == 0)
        return 0;
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        if (*q == '+' || *q == '-')
            q++;
        size_t exp_digits = strspn(q, "0123456789");
        if (exp_digits > 0)
            p = q + exp_digits;
    }
    return (size_t)(p - text);
}

static int is_decimal_number(const char *text)
{
    size_t n = decimal_number_length(text);
    return n > 0 && text[n] == '\0';
}

/* Decimal digits with an optional sign, no leading zeros. */
static int is_decimal_integer(const char *text)
{
    const char *p = text;
    if (*p == '+' || *p == '-')
        p++;
    if (!*p || (p[0] == '0' && p[1]))
        return 0;
    for (; *p; ++p)
        if (*p < '0' || *p > '9')
            return 0;
    return 1;
}

static int same_ignoring_case(const char *a, const char *b)
{
    for (; *a && *b; ++a, ++b)
        if ((*a | 0x20) != (*b | 0x20))
            return 0;
    return *a == *b;
}

/* NaN and infinity as YAML (.nan, .inf) or strtod (nan, inf, infinity) spell them. */
static int is_nonfinite_spelling(const char *v)
{
    if (*v == '+' || *v == '-')
        v++;
    if (*v == '.')
        v++;
    return same_ignoring_case(v, "nan") || same_ignoring_case(v, "inf") ||
           same_ignoring_case(v, "infinity");
}

/* The schema of the value at a locator path ("mooring.lines[0].fairlead.x"); NULL when
 * the path names no key of the schema (libcyaml then reports the unknown key). */
static const cyaml_schema_value_t *schema_at(const char *path)
{
    const cyaml_schema_value_t *v = &lw_raw_case_schema;
    const char *p = path;
    while (*p) {
        if (*p == '[') {
            if (v->type != CYAML_SEQUENCE && v->type != CYAML_SEQUENCE_FIXED)
                return NULL;
            v = v->sequence.entry;
            p = strchr(p, ']');
            if (!p)
                return NULL;
            p++;
            continue;
        }
        if (*p == '.')
            p++;
        size_t n = strcspn(p, ".[");
        if (v->type != CYAML_MAPPING)
            return NULL;
        const cyaml_schema_field_t *f = v->mapping.fields;
        while (f->key && (strlen(f->key) != n || strncmp(f->key, p, n) != 0))
            f++;
        if (!f->key)
            return NULL;
        v = &f->value;
        p += n;
    }
    return v;
}

/* The SI unit of a numeric key, for the messages (README.md, "Case file reference"). */
static const char *key_unit(const char *path)
{
    char last[128];
    const char *dot = strrchr(path, '.');
    snprintf(last, sizeof last, "%s", dot ? dot + 1 : path);
    char *bracket = strchr(last, '[');
    if (bracket)
        *bracket = '\0';
    size_t n = strlen(last);
    if (n > 3 && !strcmp(last + n - 3, "_hz"))
        return "Hz";
    if (n > 4 && !strcmp(last + n - 4, "_deg"))
        return "degrees";
    if (n > 2 && !strcmp(last + n - 2, "_s"))
        return "s";
    static const char *const table[][2] = {
        {"density", "kg/m^3"},       {"gravity", "m/s^2"},
        {"hz", "Hz"},                {"mass", "kg"},
        {"roll_inertia", "kg m^2"},
        {"weight_in_water", "N/m"},  {"axial_stiffness", "N"},
        {"wire_axial_stiffness", "N"}, {"pretension", "N"},
        {"fender_stiffness", "N/m"}, {"gamma", "dimensionless"},
        {"reflection", "dimensionless"}, {"roll_fraction", "fraction of critical"},
        {"spreading_s_max", "dimensionless"}, {"block_coefficient", "dimensionless"},
        {"midship_coefficient", "dimensionless"}, {"parallel_midbody", "fraction of L_pp"},
        /* terminal.low_frequency_damping: fractions of critical */
        {"surge", "fraction of critical"}, {"sway", "fraction of critical"},
        {"yaw", "fraction of critical"},
        /* downtime (issue 17) */
        {"target_pct", "% of time"}, {"duration_h", "h"},
        {"tail_mbl_fraction", "fraction of MBL"}, {"wire_mbl_fraction", "fraction of MBL"},
        {"wire_mbl", "N"}, {"fender_rated_reaction", "N"},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; ++i)
        if (!strcmp(last, table[i][0]))
            return table[i][1];
    return "m"; /* every other real key is a length or coordinate */
}

/* A value as quoted in a message: at most 40 characters, non-printables escaped. */
static void quote_value(const char *value, char *out, size_t size)
{
    size_t o = 0;
    for (size_t i = 0; value[i] && o + 5 < size; ++i) {
        unsigned char ch = (unsigned char)value[i];
        if (i == 40) {
            snprintf(out + o, size - o, "...");
            o += 3;
            break;
        }
        if (ch < 0x20 || ch == 0x7f || ch == '\\')
            o += (size_t)snprintf(out + o, size - o, "\\x%02x", ch);
        else
            out[o++] = (char)ch;
    }
    out[o < size ? o : size - 1] = '\0';
}

static const key_location *locator_find(const lw_case_locator *loc, const char *path);

/* Pass 1's check of a scalar at path (its key at line:column): a number key must hold
 * one whole number token (see above). */
static int check_number_text(const lw_case_locator *loc, const char *path, const char *value,
                             int value_line, int value_column, lw_error *err)
{
    const cyaml_schema_value_t *schema = schema_at(path);
    if (!schema || (schema->type != CYAML_INT && schema->type != CYAML_FLOAT))
        return LW_OK;
    char shown[200];
    quote_value(value, shown, sizeof shown);
    if (schema->type == CYAML_INT) {
        if (is_decimal_integer(value))
            return LW_OK;
        return lw_fail(err, LW_EPARSE,
                       "%s:%d:%d: key '%s' = '%s': must be a whole number (decimal digits with "
                       "an optional sign; no fraction, exponent, units or other text)",
                       loc->file, value_line, value_column, path, shown);
    }
    const key_location *k = locator_find(loc, path);
    int line = k ? k->line : value_line, column = k ? k->column : value_column;
    const char *unit = key_unit(path);
    /* "= nan m" like the range messages, when the key has a unit */
    int has_unit = strcmp(unit, "dimensionless") && strcmp(unit, "SI units") &&
                   strncmp(unit, "fraction", 8);
    char expected[96];
    if (has_unit)
        snprintf(expected, sizeof expected, "a number in SI units (%s)", unit);
    else
        snprintf(expected, sizeof expected, "a number (%s; values are SI)", unit);
    if (is_nonfinite_spelling(value))
        return lw_fail(err, LW_EPARSE,
                       "%s:%d:%d: key '%s' = %s%s%s: not a finite number (NaN and infinity are "
                       "not allowed; allowed: finite numbers, in SI units)",
                       loc->file, line, column, path, shown, has_unit ? " " : "",
                       has_unit ? unit : "");
    if (is_decimal_number(value)) {
        if (isfinite(strtod(value, NULL)))
            return LW_OK;
        return lw_fail(err, LW_EPARSE,
                       "%s:%d:%d: key '%s' = %s: not a finite number (beyond +-1.8e308)",
                       loc->file, line, column, path, shown);
    }
    if (decimal_number_length(value) > 0)
        return lw_fail(err, LW_EPARSE,
                       "%s:%d:%d: key '%s': expected %s, got '%s': a value is one decimal "
                       "number with nothing after it (no units, thousands separators, decimal "
                       "commas, '_' or 0x/0o prefixes)",
                       loc->file, line, column, path, expected, shown);
    return lw_fail(err, LW_EPARSE,
                   "%s:%d:%d: key '%s': expected %s, got '%s' (wrong type for this key)",
                   loc->file, line, column, path, expected, shown);
}

static int locator_add(lw_case_locator *loc, const char *path, int line, int column)
{
    size_t need = strlen(path) + 1;
    if (loc->paths_len + need > UINT32_MAX)
        return LW_ENOMEM;
    if (loc->n == loc->cap) {
        int cap = loc->cap ? 2 * loc->cap : 64;
        key_location *k = lw_realloc(loc->keys, (size_t)cap * sizeof *k);
        if (!k)
            return LW_ENOMEM;
        loc->keys = k;
        loc->cap = cap;
    }
    if (loc->paths_len + need > loc->paths_cap) {
        size_t cap = loc->paths_cap ? 2 * loc->paths_cap : 4096;
        while (cap < loc->paths_len + need)
            cap *= 2;
        char *p = lw_realloc(loc->paths, cap);
        if (!p)
            return LW_ENOMEM;
        loc->paths = p;
        loc->paths_cap = cap;
    }
    memcpy(loc->paths + loc->paths_len, path, need);
    key_location *k = &loc->keys[loc->n++];
    k->path_offset = (uint32_t)loc->paths_len;
    k->line = line;
    k->column = column;
    loc->paths_len += need;
    return LW_OK;
}

/* Last occurrence of the path (so a duplicate key points at the repeat), else the
 * nearest enclosing key. */
static const key_location *locator_find(const lw_case_locator *loc, const char *path)
{
    if (!loc)
        return NULL;
    char probe[256];
    snprintf(probe, sizeof probe, "%s", path);
    for (;;) {
        for (int i = loc->n - 1; i >= 0; --i)
            if (strcmp(key_path(loc, i), probe) == 0)
                return &loc->keys[i];
        char *cut = strrchr(probe, '.');
        char *bracket = strrchr(probe, '[');
        if (bracket && (!cut || bracket > cut))
            cut = bracket;
        if (!cut)
            return NULL;
        *cut = '\0';
    }
}

/* Whether the file has exactly this key (libcyaml gives an empty list as NULL, count 0). */
static int locator_has(const lw_case_locator *loc, const char *path)
{
    for (int i = 0; loc && i < loc->n; ++i)
        if (strcmp(key_path(loc, i), path) == 0)
            return 1;
    return 0;
}

const char *lw_case_where(const lw_case_locator *loc, const char *key_path, char *buf,
                          size_t size)
{
    const key_location *k = locator_find(loc, key_path);
    if (k)
        snprintf(buf, size, "%s:%d:%d", loc->file, k->line, k->column);
    else if (loc)
        snprintf(buf, size, "%s", loc->file);
    else
        snprintf(buf, size, "(built-in case)");
    return buf;
}

int lw_case_error_at_key(const lw_case_locator *loc, lw_error *err)
{
    char where[1100];
    lw_case_where(loc, err->key, where, sizeof where); /* the validator's key ("": the file) */
    return lw_error_prefix(err, "%s: ", where);
}

/* Pass 1: walk libyaml events keeping a stack of (mapping: current key | sequence:
 * index) frames to form the dotted path of each key. */
enum { FRAME_MAP, FRAME_SEQ };
typedef struct frame {
    int kind;
    int expect_key; /* mapping: next scalar is a key */
    int index;      /* sequence: next entry's index */
    size_t path_len;
} frame;

/* Scalars with an anchor (&name), so a number key given as an alias (*name) is checked
 * against the anchored text too. */
typedef struct scalar_anchor {
    char *name, *value;
} scalar_anchor;
typedef struct scalar_anchors {
    int n, cap;
    scalar_anchor *entries;
} scalar_anchors;

static char *copy_text(const char *text)
{
    size_t n = strlen(text) + 1;
    char *copy = lw_malloc(n);
    if (copy)
        memcpy(copy, text, n);
    return copy;
}

static int anchors_add(scalar_anchors *a, const char *name, const char *value, lw_error *err)
{
    if (a->n == a->cap) {
        int cap = a->cap ? 2 * a->cap : 16;
        scalar_anchor *e = lw_realloc(a->entries, (size_t)cap * sizeof *e);
        if (!e)
            return lw_fail(err, LW_ENOMEM, "out of memory reading the case");
        a->entries = e;
        a->cap = cap;
    }
    scalar_anchor *e = &a->entries[a->n];
    e->name = copy_text(name);
    e->value = copy_text(value);
    if (!e->name || !e->value) {
        lw_free(e->name);
        lw_free(e->value);
        return lw_fail(err, LW_ENOMEM, "out of memory reading the case");
    }
    a->n++;
    return LW_OK;
}

/* The latest anchor of that name (YAML lets a later anchor reuse a name). */
static const char *anchors_find(const scalar_anchors *a, const char *name)
{
    for (int i = a->n - 1; i >= 0; --i)
        if (!strcmp(a->entries[i].name, name))
            return a->entries[i].value;
    return NULL;
}

static void anchors_free(scalar_anchors *a)
{
    for (int i = 0; i < a->n; ++i) {
        lw_free(a->entries[i].name);
        lw_free(a->entries[i].value);
    }
    lw_free(a->entries);
}

static int build_locator(lw_case_locator *loc, const unsigned char *text, size_t length,
                         lw_error *err)
{
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser))
        return lw_fail(err, LW_ENOMEM, "out of memory starting the YAML parser");
    yaml_parser_set_input_string(&parser, text, length);
    frame stack[64];
    int depth = 0;
    char path[256] = "";
    int status = LW_OK, done = 0, documents = 0, number_status = LW_OK;
    scalar_anchors anchors = {0};
    lw_error number_err = {0};
    while (!done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&parser, &ev)) {
            status = lw_fail(err, LW_EPARSE, "%s:%zu:%zu: malformed YAML: %s%s%s", loc->file,
                             parser.problem_mark.line + 1, parser.problem_mark.column + 1,
                             parser.problem ? parser.problem : "syntax error",
                             parser.context ? " " : "", parser.context ? parser.context : "");
            break;
        }
        int line = (int)ev.start_mark.line + 1, column = (int)ev.start_mark.column + 1;
        if (ev.type == YAML_DOCUMENT_START_EVENT && ++documents > 1) {
            status = lw_fail(err, LW_EPARSE,
                             "%s:%d:%d: a second YAML document ('---'): a case file holds one "
                             "document",
                             loc->file, line, column);
            yaml_event_delete(&ev);
            break;
        }
        /* A node (scalar, mapping or sequence) in value position first ends the key. */
        int is_node = ev.type == YAML_SCALAR_EVENT || ev.type == YAML_MAPPING_START_EVENT ||
                      ev.type == YAML_SEQUENCE_START_EVENT || ev.type == YAML_ALIAS_EVENT;
        if (is_node && depth > 0) {
            frame *f = &stack[depth - 1];
            if (f->kind == FRAME_MAP && f->expect_key) {
                if (ev.type == YAML_SCALAR_EVENT) {
                    size_t n = strlen(path);
                    snprintf(path + n, sizeof path - n, "%s%s", n ? "." : "",
                             (const char *)ev.data.scalar.value);
                    if (locator_add(loc, path, line, column) < 0)
                        status = lw_fail(err, LW_ENOMEM, "out of memory reading the case");
                    f->expect_key = 0;
                    yaml_event_delete(&ev);
                    if (status < 0)
                        break;
                    continue;
                }
                status = lw_fail(err, LW_EPARSE, "%s:%d:%d: a key must be a plain name",
                                 loc->file, line, column);
                yaml_event_delete(&ev);
                break;
            }
            if (f->kind == FRAME_SEQ) {
                size_t n = strlen(path);
                snprintf(path + n, sizeof path - n, "[%d]", f->index++);
                if (locator_add(loc, path, line, column) < 0)
                    status = lw_fail(err, LW_ENOMEM, "out of memory reading the case");
            }
        }
        if (is_node && depth == 0 && !loc->root_kind)
            loc->root_kind = (int)ev.type;
        /* A scalar here is a mapping's value or a list entry (keys were taken above).  The
         * first bad number is kept and reported once the whole text has parsed: libyaml
         * hands over "1.0 section" of an unclosed "{depth: 1.0" before it finds the
         * syntax error, which is the error to report. */
        if (ev.type == YAML_SCALAR_EVENT && depth > 0 && status == LW_OK) {
            if (number_status == LW_OK)
                number_status = check_number_text(loc, path, (const char *)ev.data.scalar.value,
                                                  line, column, &number_err);
            if (ev.data.scalar.anchor)
                status = anchors_add(&anchors, (const char *)ev.data.scalar.anchor,
                                     (const char *)ev.data.scalar.value, err);
        }
        if (ev.type == YAML_ALIAS_EVENT && depth > 0 && status == LW_OK &&
            number_status == LW_OK) {
            const char *target = anchors_find(&anchors, (const char *)ev.data.alias.anchor);
            if (target)
                number_status = check_number_text(loc, path, target, line, column, &number_err);
        }
        if (status < 0) {
            yaml_event_delete(&ev);
            break;
        }
        switch (ev.type) {
        case YAML_MAPPING_START_EVENT:
        case YAML_SEQUENCE_START_EVENT:
            if (depth == 64) {
                status = lw_fail(err, LW_EPARSE, "%s:%d:%d: nesting deeper than 64 levels",
                                 loc->file, line, column);
                break;
            }
            stack[depth].kind = ev.type == YAML_MAPPING_START_EVENT ? FRAME_MAP : FRAME_SEQ;
            stack[depth].expect_key = 1;
            stack[depth].index = 0;
            stack[depth].path_len = strlen(path);
            depth++;
            break;
        case YAML_MAPPING_END_EVENT:
        case YAML_SEQUENCE_END_EVENT:
            depth--;
            path[stack[depth].path_len] = '\0';
            break;
        case YAML_STREAM_END_EVENT:
            done = 1;
            break;
        default:
            break;
        }
        /* After a complete value, the enclosing mapping expects its next key and the
         * path drops back to the mapping's own. */
        int value_done = ev.type == YAML_SCALAR_EVENT || ev.type == YAML_ALIAS_EVENT ||
                         ev.type == YAML_MAPPING_END_EVENT || ev.type == YAML_SEQUENCE_END_EVENT;
        if (value_done && depth > 0 && status == LW_OK) {
            frame *f = &stack[depth - 1];
            if (f->kind == FRAME_MAP) {
                f->expect_key = 1;
                path[f->path_len] = '\0';
            } else {
                path[f->path_len] = '\0';
            }
        }
        yaml_event_delete(&ev);
        if (status < 0)
            break;
    }
    yaml_parser_delete(&parser);
    anchors_free(&anchors);
    if (status == LW_OK && number_status < 0) {
        if (err)
            *err = number_err;
        status = number_status;
    }
    return status;
}

/* ---------------------------------------------------------------- libcyaml log */

typedef struct cyaml_log_capture {
    char message[512];   /* the first error line */
    /* backtrace frames, innermost first: "name" for a mapping field, "[i]" for a
     * sequence entry (0-based), "" for a mapping with no current field */
    char fields[16][128];
    int field_is_entry[16];
    int n_fields;
    int line, column;    /* innermost backtrace location, 0 when none */
} cyaml_log_capture;

static void capture_log(cyaml_log_t level, void *ctx, const char *fmt, va_list args)
{
    if (level < CYAML_LOG_ERROR)
        return;
    cyaml_log_capture *cap = ctx;
    char text[512];
    vsnprintf(text, sizeof text, fmt, args);
    size_t n = strlen(text);
    while (n && (text[n - 1] == '\n' || text[n - 1] == ' '))
        text[--n] = '\0';
    const char *body = text;
    if (strncmp(body, "Load: ", 6) == 0)
        body += 6;
    while (*body == ' ')
        body++;
    if (strncmp(body, "Backtrace", 9) == 0)
        return;
    if (strncmp(body, "in ", 3) == 0) {
        const char *q = strchr(body, '\'');
        const char *q2 = q ? strchr(q + 1, '\'') : NULL;
        if (cap->n_fields < 16) {
            int i = cap->n_fields;
            if (q2 && strstr(body, "mapping field")) {
                snprintf(cap->fields[i], sizeof cap->fields[0], "%.*s", (int)(q2 - q - 1), q + 1);
                cap->field_is_entry[i] = 0;
                cap->n_fields++;
            } else if (q2 && strstr(body, "sequence entry")) {
                /* libcyaml counts entries from 1 here; the paths use 0-based [i] */
                long entry = strtol(q + 1, NULL, 10);
                snprintf(cap->fields[i], sizeof cap->fields[0], "[%ld]", entry > 0 ? entry - 1 : 0);
                cap->field_is_entry[i] = 1;
                cap->n_fields++;
            } else if (strstr(body, "mapping")) {
                cap->fields[i][0] = '\0';
                cap->field_is_entry[i] = 0;
                cap->n_fields++;
            }
        }
        const char *l = strstr(body, "line: ");
        if (l && cap->line == 0)
            sscanf(l, "line: %d, column: %d", &cap->line, &cap->column);
        return;
    }
    if (!cap->message[0])
        snprintf(cap->message, sizeof cap->message, "%s", body);
}

/* The dotted key path of backtrace frames first..n_fields-1 ("mooring.lines[1].fairlead"). */
static void backtrace_path(const cyaml_log_capture *cap, int first, char *path, size_t size)
{
    path[0] = '\0';
    for (int i = cap->n_fields - 1; i >= first; --i) {
        if (!cap->fields[i][0])
            continue;
        size_t n = strlen(path);
        snprintf(path + n, size - n, "%s%s", n && !cap->field_is_entry[i] ? "." : "",
                 cap->fields[i]);
    }
}

/* libcyaml's event names as a person says them. */
static const char *yaml_kind_name(const char *event)
{
    if (!strncmp(event, "MAPPING", 7))
        return "a mapping {key: value, ...}";
    if (!strncmp(event, "SEQUENCE", 8))
        return "a list [...]";
    if (!strncmp(event, "SCALAR", 6) || !strncmp(event, "STRING", 6) || !strncmp(event, "INT", 3) ||
        !strncmp(event, "FLOAT", 5))
        return "a single value";
    if (!strncmp(event, "ALIAS", 5))
        return "an alias";
    return event;
}

/* YAML's spellings of NaN and infinity (.nan, .inf, -.Inf, ...). */
static int is_yaml_nonfinite(const char *v)
{
    if (*v == '+' || *v == '-')
        v++;
    return !strcmp(v, ".nan") || !strcmp(v, ".NaN") || !strcmp(v, ".NAN") || !strcmp(v, ".inf") ||
           !strcmp(v, ".Inf") || !strcmp(v, ".INF");
}

/* How many times the file has exactly this key path (a key given twice: libcyaml's
 * "already seen" shares its status with a wrong type). */
static int locator_count(const lw_case_locator *loc, const char *path)
{
    int n = 0;
    for (int i = 0; loc && i < loc->n; ++i)
        n += strcmp(key_path(loc, i), path) == 0;
    return n;
}

/* Turn the captured log into a message pointing at the key.  The kind of error is taken from
 * libcyaml's status code and leeward's own key locator, never from the wording of its log;
 * the log supplies only the names and numbers it reports (the backtrace's key path and line,
 * the offending key or value, the entry counts). */
static int report_cyaml_error(const lw_case_locator *loc, const cyaml_log_capture *cap,
                              cyaml_err_t code, lw_error *err)
{
    if (code == CYAML_ERR_OOM) /* not the file's fault: say so with the right status */
        return lw_fail(err, LW_ENOMEM, "%s: out of memory reading the case", loc->file);
    const char *msg = cap->message[0] ? cap->message : cyaml_strerror(code);
    char path[256], key_path[300];
    int missing = code == CYAML_ERR_MAPPING_FIELD_MISSING;
    /* For a missing key libcyaml's innermost frame is the mapping's current field (the last
     * key seen, or its first field), not where the problem is: drop it. */
    int first = missing && cap->n_fields > 0 && !cap->field_is_entry[0] ? 1 : 0;
    /* A list with too few or too many entries: the innermost frame is the entry count. */
    int entries = code == CYAML_ERR_SEQUENCE_ENTRIES_MIN || code == CYAML_ERR_SEQUENCE_ENTRIES_MAX;
    if (entries && cap->n_fields > 0 && cap->field_is_entry[0])
        first = 1;
    backtrace_path(cap, first, path, sizeof path);
    snprintf(key_path, sizeof key_path, "%s", path);
    const char *named = NULL;
    char where[1100];
    if (code == CYAML_ERR_INVALID_KEY) {
        /* the key is the last item of the log line ("...: name") */
        named = strrchr(msg, ':');
        named = named ? named + 1 : msg;
        while (*named == ' ')
            named++;
        size_t n = strlen(key_path);
        /* the backtrace ends at the enclosing mapping's field */
        snprintf(key_path + n, sizeof key_path - n, "%s%.*s", n ? "." : "",
                 (int)(sizeof key_path - n - 2), named);
        lw_case_where(loc, key_path, where, sizeof where);
        return lw_fail(err, LW_EPARSE,
                       "%s: unknown key '%s' (see the case-file reference in README.md for the "
                       "allowed keys%s%s)",
                       where, key_path, path[0] ? " of " : "", path);
    }
    const key_location *k = locator_find(loc, key_path);
    if (k && key_path[0])
        snprintf(where, sizeof where, "%s:%d:%d", loc->file, k->line, k->column);
    else if (cap->line > 0)
        snprintf(where, sizeof where, "%s:%d:%d", loc->file, cap->line, cap->column);
    else
        snprintf(where, sizeof where, "%s", loc->file);
    if (code == CYAML_ERR_UNEXPECTED_EVENT && key_path[0] && locator_count(loc, key_path) > 1)
        return lw_fail(err, LW_EPARSE, "%s: duplicate key '%s' (each key may appear once)",
                       where, key_path[0] ? key_path : msg);
    if (missing && !path[0]) /* a top-level key: no line to point at */
        snprintf(where, sizeof where, "%s", loc->file);
    if (entries) {
        /* the numbers libcyaml reports, in order: (have of limit min) or (limit max) */
        unsigned num[2] = {0, 0};
        int got = 0;
        for (const char *q = msg; *q && got < 2; ++q)
            if (*q >= '0' && *q <= '9') {
                num[got++] = (unsigned)strtoul(q, (char **)&q, 10);
                --q;
            }
        if (code == CYAML_ERR_SEQUENCE_ENTRIES_MIN && got == 2)
            return lw_fail(err, LW_EPARSE, "%s: key '%s': the list has %u entries, at least %u "
                           "needed", where, key_path, num[0], num[1]);
        if (code == CYAML_ERR_SEQUENCE_ENTRIES_MAX && got >= 1)
            return lw_fail(err, LW_EPARSE, "%s: key '%s': the list has more than %u entries",
                           where, key_path, num[0]);
    }
    if (missing) {
        const char *colon = strrchr(msg, ':');
        const char *name = colon ? colon + 1 : "";
        while (*name == ' ')
            name++;
        return lw_fail(err, LW_EPARSE, "%s: missing required key '%s%s%s'%s%s", where, path,
                       path[0] ? "." : "", name, path[0] ? " in " : " at the top level",
                       path);
    }
    /* a node of the wrong kind (libcyaml reports it as an invalid value or an unexpected
     * event): the two event names it gives */
    char expected[64], got[64];
    if (sscanf(msg, "Expecting %63[A-Z_], got event: %63[A-Z_]", expected, got) == 2)
        return lw_fail(err, LW_EPARSE, "%s: key '%s': expected %s, found %s (wrong type for "
                       "this key)",
                       where, key_path[0] ? key_path : "(top level)", yaml_kind_name(expected),
                       yaml_kind_name(got));
    /* the value is the last item of the log line ("...: 'text'") */
    const char *bad_value = code == CYAML_ERR_INVALID_VALUE ? strrchr(msg, ':') : NULL;
    if (bad_value) {
        bad_value += 1;
        while (*bad_value == ' ')
            bad_value++;
        char value[128];
        snprintf(value, sizeof value, "%s", bad_value);
        size_t n = strlen(value);
        if (n >= 2 && value[0] == '\'' && value[n - 1] == '\'') {
            value[n - 1] = '\0';
            memmove(value, value + 1, n - 1);
        }
        if (is_yaml_nonfinite(value))
            return lw_fail(err, LW_EPARSE,
                           "%s: key '%s' = %s: not a finite number (NaN and infinity are not "
                           "allowed)",
                           where, key_path, value);
        return lw_fail(err, LW_EPARSE, "%s: key '%s': %s (wrong type for this key)", where,
                       key_path, msg);
    }
    if (key_path[0])
        return lw_fail(err, LW_EPARSE, "%s: key '%s': %s", where, key_path, msg);
    return lw_fail(err, LW_EPARSE, "%s: %s", where, msg);
}

/* ---------------------------------------------------------------- conversion */

static int map_enum(const char *value, const char *const *names, int n, int *out,
                    const lw_case_locator *loc, const char *key, lw_error *err)
{
    for (int i = 0; i < n; ++i)
        if (strcmp(value, names[i]) == 0) {
            *out = i;
            return LW_OK;
        }
    char where[1100], allowed[512] = "";
    for (int i = 0; i < n; ++i) {
        size_t m = strlen(allowed);
        snprintf(allowed + m, sizeof allowed - m, "%s%s", i ? ", " : "", names[i]);
    }
    return lw_fail(err, LW_EINVAL, "%s: key '%s': '%s' is not allowed (one of: %s)",
                   lw_case_where(loc, key, where, sizeof where), key, value, allowed);
}

/* A file named in the case: relative paths are relative to the case file's folder. */
static void beside_case_file(const lw_case_locator *loc, const char *path, char *out, size_t size)
{
    const char *slash = strrchr(loc->file, '/');
    if (path[0] != '/' && slash)
        snprintf(out, size, "%.*s/%s", (int)(slash - loc->file), loc->file, path);
    else
        snprintf(out, size, "%s", path);
}

static double opt(const double *value, double fallback) { return value ? *value : fallback; }

/* A slope written "1:40" (vertical:horizontal, as engineers write it) or as the number
 * tan(beta) (0.025). */
static int parse_slope(const char *text, double *tan_slope, const lw_case_locator *loc,
                       const char *key, lw_error *err)
{
    char where[1100], *end;
    const char *colon = strchr(text, ':');
    double v;
    if (colon) {
        double rise = strtod(text, &end);
        if (end != colon)
            goto bad;
        double run = strtod(colon + 1, &end);
        if (*end || !(rise > 0) || !(run > 0) || !isfinite(rise) || !isfinite(run))
            goto bad;
        v = rise / run;
    } else {
        v = strtod(text, &end);
        if (*end || end == text || !(v > 0) || !isfinite(v))
            goto bad;
    }
    *tan_slope = v;
    return LW_OK;
bad:
    return lw_fail(err, LW_EINVAL,
                   "%s: key '%s' = '%s': a slope is written '1:40' (rise:run, both > 0) or as "
                   "tan(angle) > 0",
                   lw_case_where(loc, key, where, sizeof where), key, text);
}

/* 'terminal' keys on top of the seed's terminal defaults; the case's water, breakwater,
 * coast and sea state are the default layout's. */
static int convert_terminal(const raw_case *raw, lw_case *c, const lw_case_locator *loc,
                            lw_error *err)
{
    char where[1100];
    if (!raw->terminal)
        return LW_OK;
    const raw_terminal *rt = raw->terminal;
    lw_terminal_params *t = &c->terminal;
    lw_terminal_params_defaults(t);
    c->has_terminal = 1;
    t->water = c->water;
    if (c->has_breakwater) {
        t->breakwater = c->breakwater;
        t->lengths[0] = c->breakwater.length;
    }
    if (c->has_coast) {
        t->shore.rocky = c->coast.type == LW_COAST_ROCKY;
        t->shore.slope = c->coast.slope;
    }
    if (c->sea_state.spectrum == LW_SEA_PIERSON_MOSKOWITZ || c->sea_state.spectrum == LW_SEA_JONSWAP) {
        t->sea.spectrum = c->sea_state.spectrum == LW_SEA_JONSWAP ? LW_WF_SPECTRUM_JONSWAP
                                                                  : LW_WF_SPECTRUM_PM;
        t->sea.hs = c->sea_state.hs;
        t->sea.tp = 1.0 / c->sea_state.fp_hz;
        t->sea.gamma = c->sea_state.spectrum == LW_SEA_JONSWAP ? c->sea_state.gamma : 1.0;
        t->sea.s_max = c->sea_state.spreading_s_max;
        if (raw->sea_state && raw->sea_state->components)
            t->sea.n_frequencies = c->sea_state.components;
        /* directional spreading (issue 14: it was silently dropped) */
        t->sea.n_directions = c->sea_state.direction_bins;
    } else if (c->sea_state.spectrum != LW_SEA_NONE) {
        return lw_fail(err, LW_EINVAL,
                       "%s: the terminal study takes a pierson_moskowitz or jonswap sea state",
                       lw_case_where(loc, "sea_state.spectrum", where, sizeof where));
    }
    t->jetty_distance = opt(rt->jetty_distance, t->jetty_distance);
    t->ship_x = opt(rt->ship_x, t->ship_x);
    if (rt->ship) {
        t->ship.length_pp = opt(rt->ship->length_pp, t->ship.length_pp);
        t->ship.beam = opt(rt->ship->beam, t->ship.beam);
        t->ship.draft = opt(rt->ship->draft, t->ship.draft);
        t->ship.block_coefficient = opt(rt->ship->block_coefficient, t->ship.block_coefficient);
        t->ship.midship_coefficient = opt(rt->ship->midship_coefficient, t->ship.midship_coefficient);
        t->ship.parallel_midbody = opt(rt->ship->parallel_midbody, t->ship.parallel_midbody);
        if (rt->ship->strips)
            t->ship.n_strips = (int)*rt->ship->strips;
        t->ship.kg = opt(rt->ship->kg, t->ship.kg);
        t->ship.roll_gyradius = opt(rt->ship->roll_gyradius, t->ship.roll_gyradius);
        t->ship.pitch_gyradius = opt(rt->ship->pitch_gyradius, t->ship.pitch_gyradius);
        t->ship.bilge_keel_height = opt(rt->ship->bilge_keel_height, t->ship.bilge_keel_height);
        t->ship.bilge_keel_length = opt(rt->ship->bilge_keel_length, t->ship.bilge_keel_length);
    }
    if (rt->low_frequency_damping) {
        t->damping_surge = opt(rt->low_frequency_damping->surge, t->damping_surge);
        t->damping_sway = opt(rt->low_frequency_damping->sway, t->damping_sway);
        t->damping_yaw = opt(rt->low_frequency_damping->yaw, t->damping_yaw);
    }
    if (rt->mooring) {
        t->mooring.pretension = opt(rt->mooring->pretension, t->mooring.pretension);
        t->mooring.wire_ea = opt(rt->mooring->wire_axial_stiffness, t->mooring.wire_ea);
        t->mooring.tail_length = opt(rt->mooring->tail_length, t->mooring.tail_length);
        t->mooring.fender_stiffness = opt(rt->mooring->fender_stiffness, t->mooring.fender_stiffness);
    }
    if (rt->study) {
        const raw_study *st = rt->study;
        if (st->breakwater_lengths) {
            t->n_lengths = (int)st->breakwater_lengths_count;
            memcpy(t->lengths, st->breakwater_lengths, st->breakwater_lengths_count * sizeof(double));
        }
        if (st->crest_heights) {
            t->n_crests = (int)st->crest_heights_count;
            memcpy(t->crests, st->crest_heights, st->crest_heights_count * sizeof(double));
        }
        if (st->directions_deg) {
            t->n_directions = (int)st->directions_deg_count;
            memcpy(t->directions_deg, st->directions_deg, st->directions_deg_count * sizeof(double));
        }
        if (st->shores) {
            t->n_shores = (int)st->shores_count;
            for (unsigned i = 0; i < st->shores_count; ++i) {
                char key[64];
                snprintf(key, sizeof key, "terminal.study.shores[%u]", i);
                if (!strcmp(st->shores[i], "rocky")) {
                    t->shores[i].rocky = 1;
                    t->shores[i].slope = 0.5; /* a 1:2 rock face (the library's default) */
                } else {
                    t->shores[i].rocky = 0;
                    LW_TRY(parse_slope(st->shores[i], &t->shores[i].slope, loc, key, err));
                }
            }
        }
    }
    if (rt->transfer) {
        t->transfer_f_min = opt(rt->transfer->from_hz, t->transfer_f_min);
        t->transfer_f_max = opt(rt->transfer->to_hz, t->transfer_f_max);
        if (rt->transfer->count)
            t->n_transfer = (int)*rt->transfer->count;
        t->transfer_direction_deg = opt(rt->transfer->direction_deg, t->transfer_direction_deg);
    }
    if (rt->radiation_damping) {
        static const char *const models[] = {"haskind_3d", "strip"};
        LW_TRY(map_enum(rt->radiation_damping, models, 2, &t->radiation_model, loc,
                        "terminal.radiation_damping", err));
    }
    if (rt->mesh_refinement)
        t->mesh_refinement = (int)*rt->mesh_refinement;
    if (rt->threads)
        t->threads = (int)*rt->threads;
    int st = lw_terminal_params_validate(t, err);
    return st < 0 ? lw_case_error_at_key(loc, err) : LW_OK;
}

/* 'climate' and 'downtime' keys (issue 17) on top of the terminal's (run after it). */
static int convert_downtime(const raw_case *raw, lw_case *c, const lw_case_locator *loc,
                            lw_error *err)
{
    char where[1100];
    if (!raw->climate && !raw->downtime)
        return LW_OK;
    lw_downtime_params *d = &c->downtime;
    lw_downtime_params_defaults(d);
    if (c->has_terminal) {
        d->reference_hs = c->terminal.sea.hs;
        d->spectrum = c->terminal.sea.spectrum;
        d->gamma = c->terminal.sea.spectrum == LW_WF_SPECTRUM_JONSWAP ? c->terminal.sea.gamma : 3.3;
    }
    if (raw->climate) {
        const raw_climate *rc = raw->climate;
        c->has_climate = 1;
        if (rc->file)
            beside_case_file(loc, rc->file, c->climate_file, sizeof c->climate_file);
        if (rc->spectrum) {
            static const char *const kinds[] = {"pierson_moskowitz", "jonswap"};
            int k = 0;
            LW_TRY(map_enum(rc->spectrum, kinds, 2, &k, loc, "climate.spectrum", err));
            d->spectrum = k == 1 ? LW_WF_SPECTRUM_JONSWAP : LW_WF_SPECTRUM_PM;
        }
        if (rc->gamma && d->spectrum != LW_WF_SPECTRUM_JONSWAP)
            return lw_fail(err, LW_EINVAL, "%s: 'climate.gamma' applies to spectrum: jonswap only",
                           lw_case_where(loc, "climate.gamma", where, sizeof where));
        d->gamma = opt(rc->gamma, d->gamma);
        d->s_max = opt(rc->spreading_s_max, d->s_max);
        if (rc->direction_bins)
            d->direction_bins = (int)*rc->direction_bins;
        else if (d->s_max > 0)
            d->direction_bins = 9;
        if (rc->direction_bins && !(d->s_max > 0))
            return lw_fail(err, LW_EINVAL, "%s: 'climate.direction_bins' needs a spread sea "
                           "(climate.spreading_s_max > 0)",
                           lw_case_where(loc, "climate.direction_bins", where, sizeof where));
    }
    if (raw->downtime) {
        const raw_downtime *rd = raw->downtime;
        c->has_downtime = 1;
        d->duration_h = opt(rd->duration_h, d->duration_h);
        if (rd->target_pct) {
            d->has_target = 1;
            d->target_pct = *rd->target_pct;
        }
        d->reference_hs = opt(rd->reference_hs, d->reference_hs);
        if (rd->tp_nodes)
            d->tp_nodes = (int)*rd->tp_nodes;
        if (rd->hs_nodes)
            d->hs_nodes = (int)*rd->hs_nodes;
        if (rd->loads) {
            d->tail_mbl_fraction = opt(rd->loads->tail_mbl_fraction, d->tail_mbl_fraction);
            d->wire_mbl = opt(rd->loads->wire_mbl, d->wire_mbl);
            d->wire_mbl_fraction = opt(rd->loads->wire_mbl_fraction, d->wire_mbl_fraction);
            d->fender_rated_reaction = opt(rd->loads->fender_rated_reaction, d->fender_rated_reaction);
        }
    }
    const char *ship_type = raw->downtime && raw->downtime->ship_type ? raw->downtime->ship_type
                                                                      : "gas_carrier";
    if (strcmp(ship_type, "none") != 0) {
        int st = lw_motion_criteria_from_table(lw_pianc_1995_table,
                                               "data/pianc_1995_motion_criteria.csv", ship_type,
                                               &d->motions, err);
        if (st < 0) {
            char why[sizeof err->message];
            snprintf(why, sizeof why, "%s", err ? err->message : "");
            return lw_fail(err, st, "%s: key 'downtime.ship_type': %s (or 'none': the user's "
                           "limits alone)",
                           lw_case_where(loc, "downtime.ship_type", where, sizeof where), why);
        }
    } else
        snprintf(d->motions.source, sizeof d->motions.source, "user");
    const raw_dt_limits *lim = raw->downtime ? raw->downtime->limits : NULL;
    if (lim) {
        const double *const p2p[LW_DT_N_MOTIONS] = {
            lim->surge_peak_to_peak_m, lim->sway_peak_to_peak_m, lim->heave_peak_to_peak_m,
            lim->roll_peak_to_peak_deg, lim->pitch_peak_to_peak_deg, lim->yaw_peak_to_peak_deg};
        const double *const amp[LW_DT_N_MOTIONS] = {
            lim->surge_amplitude_m, lim->sway_amplitude_m, lim->heave_amplitude_m,
            lim->roll_amplitude_deg, lim->pitch_amplitude_deg, lim->yaw_amplitude_deg};
        for (int m = 0; m < LW_DT_N_MOTIONS; ++m) {
            const char *unit = m >= LW_DT_ROLL ? "deg" : "m";
            char key[96];
            snprintf(key, sizeof key, "downtime.limits.%s_peak_to_peak_%s", lw_dt_motion_names[m], unit);
            if (p2p[m] && amp[m])
                return lw_fail(err, LW_EINVAL, "%s: give %s_peak_to_peak_%s or %s_amplitude_%s, "
                               "not both", lw_case_where(loc, key, where, sizeof where),
                               lw_dt_motion_names[m], unit, lw_dt_motion_names[m], unit);
            const double *v = p2p[m] ? p2p[m] : amp[m];
            if (!v)
                continue;
            if (!p2p[m])
                snprintf(key, sizeof key, "downtime.limits.%s_amplitude_%s", lw_dt_motion_names[m], unit);
            if (!(*v > 0) || !isfinite(*v))
                return lw_fail(err, LW_EINVAL, "%s: key '%s' = %g %s: must be > 0",
                               lw_case_where(loc, key, where, sizeof where), key, *v, unit);
            d->motions.has[m] = 1;
            d->motions.limit[m] = *v;
            d->motions.peak_to_peak[m] = p2p[m] != NULL;
            d->motions.user[m] = 1;
        }
    }
    int any = 0;
    for (int m = 0; m < LW_DT_N_MOTIONS; ++m)
        any |= d->motions.has[m];
    if (!any)
        return lw_fail(err, LW_EINVAL, "%s: no motion criteria: downtime.ship_type 'none' needs "
                       "downtime.limits",
                       lw_case_where(loc, "downtime", where, sizeof where));
    int st = lw_downtime_params_validate(d, err);
    return st < 0 ? lw_case_error_at_key(loc, err) : LW_OK;
}

/* Plan-view keys: breakwater, coast, regular, probes, map and the sea state's wave-field
 * extras. */
static int convert_wavefield(const raw_case *raw, lw_case *c, const lw_case_locator *loc,
                             lw_error *err)
{
    char where[1100];
    if (raw->breakwater) {
        const raw_breakwater *b = raw->breakwater;
        c->has_breakwater = 1;
        c->breakwater.length = b->length;
        c->breakwater.distance_from_coast = b->distance_from_coast;
        c->breakwater.crest_height = opt(b->crest_height, c->breakwater.crest_height);
        c->breakwater.crest_width = opt(b->crest_width, c->breakwater.crest_width);
        c->breakwater.reflection = opt(b->reflection, c->breakwater.reflection);
        if (b->seaward_slope)
            LW_TRY(parse_slope(b->seaward_slope, &c->breakwater.seaward_slope, loc,
                               "breakwater.seaward_slope", err));
        if (b->type) {
            static const char *const kinds[] = {"rubble_mound", "impermeable", "floating"};
            int kind = 0;
            LW_TRY(map_enum(b->type, kinds, 3, &kind, loc, "breakwater.type", err));
            c->breakwater.type = (lw_breakwater_type)kind;
        }
        /* a floating breakwater reflects with its own moored R(omega): a given face factor
         * would be ignored */
        if (c->breakwater.type == LW_BREAKWATER_FLOATING && b->reflection)
            return lw_fail(err, LW_EINVAL,
                           "%s: key 'breakwater.reflection' is not used with type floating: the "
                           "seaward face reflects with the "
                           "section's own moored R(omega) (computed from section, body and "
                           "mooring); remove the key",
                           lw_case_where(loc, "breakwater.reflection", where, sizeof where));
        /* the transmission formulae of a fixed breakwater need its crest and face: no
         * silent zero defaults */
        if (c->breakwater.type != LW_BREAKWATER_FLOATING &&
            (!b->crest_height || !b->crest_width || !b->seaward_slope))
            return lw_fail(err, LW_EINVAL,
                           "%s: a %s breakwater needs 'crest_height' (m), 'crest_width' (m) and "
                           "'seaward_slope' (e.g. \"1:1.5\") for its transmission",
                           lw_case_where(loc, "breakwater", where, sizeof where),
                           c->breakwater.type == LW_BREAKWATER_IMPERMEABLE ? "impermeable"
                                                                           : "rubble_mound");
    }
    if (raw->coast) {
        static const char *const kinds[] = {"beach", "rocky", "given", "smooth"};
        int kind = 0;
        LW_TRY(map_enum(raw->coast->type, kinds, 4, &kind, loc, "coast.type", err));
        c->has_coast = 1;
        c->coast.type = (lw_coast_type)kind;
        if (raw->coast->slope)
            LW_TRY(parse_slope(raw->coast->slope, &c->coast.slope, loc, "coast.slope", err));
        else if (kind != LW_COAST_GIVEN)
            return lw_fail(err, LW_EINVAL, "%s: coast type '%s' needs 'slope' (e.g. 1:40)",
                           lw_case_where(loc, "coast", where, sizeof where), raw->coast->type);
        c->coast.reflection = opt(raw->coast->reflection, 0.0);
        if (kind == LW_COAST_GIVEN && !raw->coast->reflection)
            return lw_fail(err, LW_EINVAL,
                           "%s: coast type 'given' needs 'reflection' (K_r, 0 to 1)",
                           lw_case_where(loc, "coast", where, sizeof where));
    }
    if (raw->regular) {
        const raw_regular *r = raw->regular;
        if (r->periods_s_count > LW_CASE_MAX_PERIODS ||
            r->directions_deg_count > LW_CASE_MAX_DIRECTIONS)
            return lw_fail(err, LW_EINVAL, "%s: at most %d periods and %d directions",
                           lw_case_where(loc, "regular", where, sizeof where),
                           LW_CASE_MAX_PERIODS, LW_CASE_MAX_DIRECTIONS);
        c->n_periods = (int)r->periods_s_count;
        c->n_directions = (int)r->directions_deg_count;
        memcpy(c->periods_s, r->periods_s, r->periods_s_count * sizeof(double));
        memcpy(c->directions_deg, r->directions_deg, r->directions_deg_count * sizeof(double));
        c->regular_height = r->height;
    }
    if (raw->probes_count > LW_CASE_MAX_PROBES)
        return lw_fail(err, LW_EINVAL, "%s: at most %d probes",
                       lw_case_where(loc, "probes", where, sizeof where), LW_CASE_MAX_PROBES);
    if (raw->probes_count > 0) {
        c->probes = lw_calloc(raw->probes_count, sizeof *c->probes);
        if (!c->probes)
            return lw_fail(err, LW_ENOMEM, "out of memory for %u probes", raw->probes_count);
        c->n_probes = (int)raw->probes_count;
        for (int i = 0; i < c->n_probes; ++i) {
            const raw_probe *rp = &raw->probes[i];
            int control = 0;
            for (const char *q = rp->name; *q; ++q)
                control |= (unsigned char)*q < 0x20 || *q == 0x7f;
            if (strlen(rp->name) >= sizeof c->probes[i].name || strpbrk(rp->name, ",\"\n") ||
                control) {
                char key[64];
                snprintf(key, sizeof key, "probes[%d].name", i);
                return lw_fail(err, LW_EINVAL,
                               "%s: key '%s': a probe name has at most %zu characters and no "
                               "commas, quotes or control characters (tab, newline, escape, ...)",
                               lw_case_where(loc, key, where, sizeof where), key,
                               sizeof c->probes[i].name - 1);
            }
            snprintf(c->probes[i].name, sizeof c->probes[i].name, "%s", rp->name);
            c->probes[i].x = rp->x;
            c->probes[i].y = rp->y;
        }
    }
    if (raw->map) {
        c->has_map = 1;
        c->map.x_min = raw->map->x_min;
        c->map.x_max = raw->map->x_max;
        c->map.y_min = raw->map->y_min;
        c->map.y_max = raw->map->y_max;
        if (raw->map->nx < 1 || raw->map->nx > 2000 || raw->map->ny < 1 || raw->map->ny > 2000)
            return lw_fail(err, LW_EINVAL, "%s: map nx = %ld, ny = %ld: allowed 1 to 2000 each",
                           lw_case_where(loc, "map", where, sizeof where), raw->map->nx,
                           raw->map->ny);
        c->map.nx = (int)raw->map->nx;
        c->map.ny = (int)raw->map->ny;
    }
    if (raw->sea_state) {
        const raw_sea_state *ss = raw->sea_state;
        c->sea_state.direction_deg = opt(ss->direction_deg, c->sea_state.direction_deg);
        c->sea_state.spreading_s_max = opt(ss->spreading_s_max, 0.0);
        if (ss->components)
            c->sea_state.components = (int)*ss->components;
        if (ss->direction_bins)
            c->sea_state.direction_bins = (int)*ss->direction_bins;
    }
    return LW_OK;
}

static int convert(const raw_case *raw, lw_case *c, const lw_case_locator *loc, lw_error *err)
{
    char where[1100];
    lw_case_defaults(c);
    if (!raw->water)
        return lw_fail(err, LW_EINVAL, "%s: the case has no 'water' section (required: depth)",
                       loc->file);
    c->water.depth = raw->water->depth;
    c->water.density = opt(raw->water->density, c->water.density);
    c->water.gravity = opt(raw->water->gravity, c->water.gravity);

    if (raw->section) {
        static const char *const shapes[] = {"rectangle", "mesh"};
        LW_TRY(map_enum(raw->section->shape, shapes, 2, &c->section.shape, loc, "section.shape",
                        err));
        if (c->section.shape == LW_SHAPE_RECTANGLE) {
            if (!raw->section->breadth || !raw->section->draft)
                return lw_fail(err, LW_EINVAL,
                               "%s: a rectangle section needs 'breadth' and 'draft' (m)",
                               lw_case_where(loc, "section", where, sizeof where));
            c->section.breadth = *raw->section->breadth;
            c->section.draft = *raw->section->draft;
            if (raw->section->file)
                return lw_fail(err, LW_EINVAL,
                               "%s: key 'section.file' goes with shape: mesh, not rectangle",
                               lw_case_where(loc, "section.file", where, sizeof where));
        } else {
            if (!raw->section->file)
                return lw_fail(err, LW_EINVAL,
                               "%s: a mesh section needs 'file' (a Gmsh MSH 2.2 file)",
                               lw_case_where(loc, "section", where, sizeof where));
            beside_case_file(loc, raw->section->file, c->section.mesh_file,
                             sizeof c->section.mesh_file);
            if (raw->section->breadth || raw->section->draft)
                return lw_fail(err, LW_EINVAL,
                               "%s: 'breadth' and 'draft' go with shape: rectangle; a mesh "
                               "section takes its geometry from the file",
                               lw_case_where(loc, "section", where, sizeof where));
        }
    } else {
        c->section.shape = -1; /* no section: only analyses that need none may run */
    }
    if (raw->rotation_centre) {
        c->rotation_x = opt(raw->rotation_centre->x, 0.0);
        c->rotation_z = opt(raw->rotation_centre->z, 0.0);
    }

    if (raw->frequencies) {
        const raw_frequencies *f = raw->frequencies;
        int has_list = f->hz != NULL || locator_has(loc, "frequencies.hz"), has_range = f->from_hz || f->to_hz || f->count;
        if (has_list && has_range)
            return lw_fail(err, LW_EINVAL,
                           "%s: give either 'hz: [...]' or 'from_hz', 'to_hz', 'count', not both",
                           lw_case_where(loc, "frequencies", where, sizeof where));
        if (has_list) {
            if (f->hz_count == 0)
                return lw_fail(err, LW_EINVAL,
                               "%s: key 'frequencies.hz': the frequency list is empty (give at "
                               "least one frequency > 0 Hz)",
                               lw_case_where(loc, "frequencies.hz", where, sizeof where));
            for (unsigned i = 0; i < f->hz_count; ++i) {
                char key[64];
                snprintf(key, sizeof key, "frequencies.hz[%u]", i);
                if (!isfinite(f->hz[i]) || f->hz[i] <= 0)
                    return lw_fail(err, LW_EINVAL,
                                   "%s: key '%s' = %g: a frequency must be finite and > 0 Hz",
                                   lw_case_where(loc, key, where, sizeof where), key, f->hz[i]);
                if (i > 0 && f->hz[i] <= f->hz[i - 1])
                    return lw_fail(err, LW_EINVAL,
                                   "%s: key '%s' = %g: frequencies must be strictly increasing "
                                   "(previous %g), without duplicates",
                                   lw_case_where(loc, key, where, sizeof where), key, f->hz[i],
                                   f->hz[i - 1]);
            }
            LW_TRY(lw_case_set_frequencies(c, f->hz, (int)f->hz_count, err));
        } else if (has_range) {
            if (!f->from_hz || !f->to_hz || !f->count)
                return lw_fail(err, LW_EINVAL,
                               "%s: a frequency range needs all of 'from_hz', 'to_hz', 'count'",
                               lw_case_where(loc, "frequencies", where, sizeof where));
            double lo = *f->from_hz, hi = *f->to_hz;
            long n = *f->count;
            if (!isfinite(lo) || lo <= 0)
                return lw_fail(err, LW_EINVAL, "%s: key 'frequencies.from_hz' = %g: must be > 0 Hz",
                               lw_case_where(loc, "frequencies.from_hz", where, sizeof where), lo);
            if (!isfinite(hi) || hi <= lo)
                return lw_fail(err, LW_EINVAL,
                               "%s: key 'frequencies.to_hz' = %g: must be > from_hz = %g",
                               lw_case_where(loc, "frequencies.to_hz", where, sizeof where), hi,
                               lo);
            if (n < 2 || n > LW_CASE_MAX_FREQUENCIES)
                return lw_fail(err, LW_EINVAL, "%s: key 'frequencies.count' = %ld: allowed 2 to %d",
                               lw_case_where(loc, "frequencies.count", where, sizeof where), n,
                               LW_CASE_MAX_FREQUENCIES);
            double *hz = lw_malloc((size_t)n * sizeof *hz);
            if (!hz)
                return lw_fail(err, LW_ENOMEM, "out of memory for %ld frequencies", n);
            for (long i = 0; i < n; ++i)
                hz[i] = lo + (hi - lo) * (double)i / (double)(n - 1);
            int st = lw_case_set_frequencies(c, hz, (int)n, err);
            lw_free(hz);
            LW_TRY(st);
        } else {
            return lw_fail(err, LW_EINVAL,
                           "%s: 'frequencies' needs 'hz: [...]' or 'from_hz', 'to_hz', 'count'",
                           lw_case_where(loc, "frequencies", where, sizeof where));
        }
    }

    if (raw->method) {
        static const char *const methods[] = {"fem", "eigenfunction"};
        LW_TRY(map_enum(raw->method, methods, 2, &c->method, loc, "method", err));
    }
    if (raw->fem) {
        if (raw->fem->refinement)
            c->fem.refinement = (int)*raw->fem->refinement;
        if (raw->fem->radiation) {
            static const char *const kinds[] = {"dtn", "damper"};
            LW_TRY(map_enum(raw->fem->radiation, kinds, 2, &c->fem.radiation, loc,
                            "fem.radiation", err));
        }
        c->fem.radiation_distance = opt(raw->fem->radiation_distance, 0.0);
        if (raw->fem->evanescent_modes)
            c->fem.evanescent_modes = (int)*raw->fem->evanescent_modes;
        if (raw->fem->threads)
            c->fem.threads = (int)*raw->fem->threads;
        if (raw->fem->max_unknowns)
            c->fem.max_unknowns = *raw->fem->max_unknowns;
        if (raw->fem->solver) {
            static const char *const solvers[] = {"auto", "condensed", "sparse"};
            static const int solver_values[] = {LW_FEM_SOLVER_AUTO, LW_FEM_SOLVER_CONDENSED,
                                                LW_FEM_SOLVER_SPARSE};
            int which = 0;
            LW_TRY(map_enum(raw->fem->solver, solvers, 3, &which, loc, "fem.solver", err));
            c->fem.solver = solver_values[which];
        }
    }
    if (raw->eigenfunction && raw->eigenfunction->modes)
        c->eigen_modes = (int)*raw->eigenfunction->modes;

    if (raw->body) {
        c->has_body = 1;
        c->body.mass = raw->body->mass;
        c->body.cog_x = opt(raw->body->centre_of_gravity ? raw->body->centre_of_gravity->x : NULL, 0);
        c->body.cog_z = opt(raw->body->centre_of_gravity ? raw->body->centre_of_gravity->z : NULL, 0);
        c->body.roll_inertia = raw->body->roll_inertia;
        c->body.length = raw->body->length;
        c->body.allow_imbalance = raw->body->allow_imbalance && *raw->body->allow_imbalance;
        lw_case_where(loc, "body.mass", c->body.mass_where, sizeof c->body.mass_where);
    }
    if (raw->damping) {
        const raw_damping *d = raw->damping;
        c->roll_damping_fraction = opt(d->roll_fraction, 0.0);
        const raw_modes3 *groups[2] = {d->linear, d->quadratic};
        double *dest[2] = {c->damping.linear, c->damping.quadratic};
        for (int g = 0; g < 2; ++g)
            if (groups[g]) {
                dest[g][0] = opt(groups[g]->sway, 0.0);
                dest[g][1] = opt(groups[g]->heave, 0.0);
                dest[g][2] = opt(groups[g]->roll, 0.0);
            }
        if (d->viscous) {
            static const char *const kinds[] = {"none", "separation"};
            LW_TRY(map_enum(d->viscous, kinds, 2, &c->damping.viscous, loc, "damping.viscous",
                            err));
        }
        if (d->corners) {
            c->damping.n_corners = (int)d->corners_count;
            for (unsigned k = 0; k < d->corners_count && k < 16; ++k) {
                c->damping.corner_x[k] = d->corners[k].x;
                c->damping.corner_z[k] = d->corners[k].z;
            }
        }
        c->damping.kinematic_viscosity = opt(d->kinematic_viscosity, c->damping.kinematic_viscosity);
    }
    if (raw->waves) {
        c->has_wave_height = 1;
        c->wave_height = raw->waves->height;
    }
    if (raw->drift) {
        c->drift.low_frequency_damping =
            opt(raw->drift->low_frequency_damping, c->drift.low_frequency_damping);
        if (raw->drift->linearise_about) {
            static const char *const states[] = {"offset", "rest"};
            LW_TRY(map_enum(raw->drift->linearise_about, states, 2, &c->drift.linearise_about,
                            loc, "drift.linearise_about", err));
        }
        if (raw->drift->qtf) {
            static const char *const kinds[] = {"newman", "full"};
            LW_TRY(map_enum(raw->drift->qtf, kinds, 2, &c->drift.qtf, loc, "drift.qtf", err));
        }
    }
    if (raw->environment) {
        c->environment.current_speed = opt(raw->environment->current_speed, 0.0);
        c->environment.drag_coefficient =
            opt(raw->environment->drag_coefficient, c->environment.drag_coefficient);
        c->environment.wind_force = opt(raw->environment->wind_force, 0.0);
    }
    if (raw->design) {
        c->design.duration_h = opt(raw->design->duration_h, c->design.duration_h);
        c->design.safety_factor = opt(raw->design->safety_factor, c->design.safety_factor);
    }

    if (raw->mooring) {
        if (raw->mooring->lines_count > LW_CASE_MAX_LINES)
            return lw_fail(err, LW_EINVAL, "%s: %u mooring lines: at most %d are allowed",
                           lw_case_where(loc, "mooring.lines", where, sizeof where),
                           raw->mooring->lines_count, LW_CASE_MAX_LINES);
        c->n_lines = (int)raw->mooring->lines_count;
        for (int i = 0; i < c->n_lines; ++i) {
            const raw_line *r = &raw->mooring->lines[i];
            lw_line_spec *l = &c->lines[i];
            memset(l, 0, sizeof *l);
            if (strlen(r->name) >= sizeof l->name) {
                char key[64];
                snprintf(key, sizeof key, "mooring.lines[%d].name", i);
                return lw_fail(err, LW_EINVAL, "%s: key '%s': a line name has at most %zu characters",
                               lw_case_where(loc, key, where, sizeof where), key,
                               sizeof l->name - 1);
            }
            snprintf(l->name, sizeof l->name, "%s", r->name);
            l->count = r->count ? (int)*r->count : 1;
            l->fairlead_x = r->fairlead->x;
            l->fairlead_z = r->fairlead->z;
            l->anchor_x = r->anchor->x;
            l->anchor_z = r->anchor->z;
            l->length = r->length;
            l->weight_in_water = r->weight_in_water;
            l->axial_stiffness = opt(r->axial_stiffness, 0.0);
            /* the bed is z = -depth: an anchor above it hangs its line free (catenary.h);
             * within 1e-6 of the depth the anchor is on the bed */
            l->anchor_height = l->anchor_z + c->water.depth;
            if (fabs(l->anchor_height) <= 1e-6 * c->water.depth)
                l->anchor_height = 0.0;
            if (r->breaking_load) {
                char key[64];
                snprintf(key, sizeof key, "mooring.lines[%d].breaking_load", i);
                if (!(isfinite(*r->breaking_load) && *r->breaking_load > 0 &&
                      *r->breaking_load <= 1e12))
                    return lw_fail(err, LW_EINVAL,
                                   "%s: key '%s' = %g is out of range (allowed: finite, above 0 "
                                   "to 1e+12 N)",
                                   lw_case_where(loc, key, where, sizeof where), key,
                                   *r->breaking_load);
                l->breaking_load = *r->breaking_load;
            }
        }
    }

    if (raw->sea_state) {
        static const char *const kinds[] = {"bretschneider", "pierson_moskowitz", "jonswap"};
        int kind = 0;
        LW_TRY(map_enum(raw->sea_state->spectrum, kinds, 3, &kind, loc, "sea_state.spectrum",
                        err));
        c->sea_state.spectrum = kind + 1; /* enum lw_sea_kind: 0 is "no sea state" */
        c->sea_state.hs = raw->sea_state->hs;
        if (raw->sea_state->fp_hz && raw->sea_state->tp_s)
            return lw_fail(err, LW_EINVAL, "%s: give 'fp_hz' or 'tp_s', not both",
                           lw_case_where(loc, "sea_state", where, sizeof where));
        if (raw->sea_state->fp_hz)
            c->sea_state.fp_hz = *raw->sea_state->fp_hz;
        else if (raw->sea_state->tp_s) {
            /* checked as written: a message about 1/tp_s would name a key not in the file */
            double tp = *raw->sea_state->tp_s;
            if (!(tp >= 0.01 && tp <= 1.0e4))
                return lw_fail(err, LW_EINVAL,
                               "%s: key 'sea_state.tp_s' = %g s is out of range (allowed: 0.01 "
                               "to 10000 s, the peak period in seconds; or give fp_hz in Hz)",
                               lw_case_where(loc, "sea_state.tp_s", where, sizeof where), tp);
            c->sea_state.fp_hz = 1.0 / tp;
            c->sea_state.tp_s = tp;
        }
        else
            return lw_fail(err, LW_EINVAL, "%s: the sea state needs 'fp_hz' or 'tp_s'",
                           lw_case_where(loc, "sea_state", where, sizeof where));
        c->sea_state.gamma = opt(raw->sea_state->gamma, c->sea_state.gamma);
        if (raw->sea_state->gamma && c->sea_state.spectrum != LW_SEA_JONSWAP)
            return lw_fail(err, LW_EINVAL, "%s: 'gamma' applies to spectrum: jonswap only",
                           lw_case_where(loc, "sea_state.gamma", where, sizeof where));
    }
    LW_TRY(convert_wavefield(raw, c, loc, err));
    LW_TRY(convert_terminal(raw, c, loc, err));
    LW_TRY(convert_downtime(raw, c, loc, err));
    if (raw->compare && raw->compare->configuration) {
        static const char *const configs[] = {"none", "C1", "C2", "C3"};
        LW_TRY(map_enum(raw->compare->configuration, configs, 4, &c->flume_configuration, loc,
                        "compare.configuration", err));
    }
    if (raw->compare && raw->compare->measured) {
        beside_case_file(loc, raw->compare->measured, c->measured_file, sizeof c->measured_file);
    }
    if (raw->section && raw->section->length) {
        c->section.has_length = 1;
        c->section.length = *raw->section->length;
    }
    if (raw->output) {
        c->output.netcdf = raw->output->netcdf && *raw->output->netcdf;
        if (raw->output->wamit)
            snprintf(c->output.wamit_prefix, sizeof c->output.wamit_prefix, "%s",
                     raw->output->wamit);
        c->output.wamit_ulen = opt(raw->output->wamit_ulen, c->output.wamit_ulen);
    }
    return LW_OK;
}

/* ---------------------------------------------------------------- entry points */

/* libcyaml's allocations go through the library allocator too, so the fault-injection
 * tests reach them (size 0 frees, as cyaml_mem does). */
static void *cyaml_lw_mem(void *ctx, void *ptr, size_t size)
{
    (void)ctx;
    if (size == 0) {
        lw_free(ptr);
        return NULL;
    }
    return lw_realloc(ptr, size);
}

void lw_case_locator_free(lw_case_locator **loc)
{
    if (!loc || !*loc)
        return;
    locator_free(*loc);
    lw_free(*loc);
    *loc = NULL;
}

int lw_case_locate_error(const lw_case_locator *loc, lw_error *err)
{
    if (!loc || !err || err->code == LW_OK)
        return err ? err->code : LW_OK;
    size_t flen = strlen(loc->file);
    if (flen && !strncmp(err->message, loc->file, flen))
        return err->code; /* already located */
    /* only errors that name a key of this file (the validators' lw_fail_key) are located */
    if (!err->key[0] || !locator_find(loc, err->key))
        return err->code;
    return lw_case_error_at_key(loc, err);
}

static int read_string_located(lw_case *c, const char *text, size_t length, const char *name,
                               lw_case_locator **keep, lw_error *err);

int lw_case_read_yaml_string(lw_case *c, const char *text, size_t length, const char *name,
                             lw_error *err)
{
    return read_string_located(c, text, length, name, NULL, err);
}

/* The reader; with keep, the locator is handed to the caller on success. */
static int read_string_located(lw_case *c, const char *text, size_t length, const char *name,
                               lw_case_locator **keep, lw_error *err)
{
    memset(c, 0, sizeof *c);
    lw_case_locator loc = {0};
    snprintf(loc.file, sizeof loc.file, "%s", name);
    int status = build_locator(&loc, (const unsigned char *)text, length, err);
    if (status < 0) {
        locator_free(&loc);
        return status;
    }
    if (loc.root_kind != 0 && loc.root_kind != YAML_MAPPING_START_EVENT) {
        locator_free(&loc);
        return lw_fail(err, LW_EPARSE,
                       "%s:1:1: the case file must be a mapping of keys (water: ..., section: "
                       "...), not %s",
                       name, loc.root_kind == YAML_SEQUENCE_START_EVENT ? "a list" : "a single value");
    }
    if (loc.n == 0) {
        locator_free(&loc);
        return lw_fail(err, LW_EPARSE, "%s: the case file is empty (it needs at least 'water')",
                       name);
    }
    cyaml_log_capture cap = {0};
    cyaml_config_t config = {
        .log_fn = capture_log,
        .log_ctx = &cap,
        .mem_fn = cyaml_lw_mem,
        .log_level = CYAML_LOG_ERROR,
        .flags = CYAML_CFG_DEFAULT,
    };
    raw_case *raw = NULL;
    cyaml_err_t cerr = cyaml_load_data((const uint8_t *)text, length, &config,
                                       &lw_raw_case_schema, (cyaml_data_t **)&raw, NULL);
    if (cerr != CYAML_OK) {
        status = report_cyaml_error(&loc, &cap, cerr, err);
        if (raw)
            cyaml_free(&config, &lw_raw_case_schema, raw, 0);
        locator_free(&loc);
        return status;
    }
    status = convert(raw, c, &loc, err);
    cyaml_free(&config, &lw_raw_case_schema, raw, 0);
    snprintf(c->source, sizeof c->source, "%s", name);
    if (status == LW_OK)
        status = lw_case_validate(c, &loc, err);
    if (status == LW_OK && keep) {
        *keep = lw_malloc(sizeof **keep);
        if (*keep) {
            **keep = loc;
            loc.keys = NULL;
            loc.paths = NULL;
        } else {
            status = lw_fail(err, LW_ENOMEM, "out of memory reading the case");
        }
    }
    locator_free(&loc);
    if (status < 0)
        lw_case_free(c);
    return status;
}

int lw_case_read_yaml(lw_case *c, const char *path, lw_error *err)
{
    return lw_case_read_yaml_located(c, path, NULL, err);
}

int lw_case_read_yaml_located(lw_case *c, const char *path, lw_case_locator **loc,
                              lw_error *err)
{
    if (loc)
        *loc = NULL;
    memset(c, 0, sizeof *c);
    char *text = NULL;
    size_t n = 0;
    /* the size is checked before anything is allocated (input_file.h) */
    LW_TRY(lw_input_read(path, LW_CASE_FILE_MAX_BYTES, "case file", &text, &n, err));
    int status = read_string_located(c, text, n, path, loc, err);
    lw_free(text);
    return status;
}

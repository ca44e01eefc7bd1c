/* input_file.h: reading an input file (case, mesh, measured table) in bounded time and
 * memory.  The file is opened with O_NONBLOCK (a FIFO does not block the open), must be a
 * regular file (FIFOs, devices such as /dev/zero and folders are refused), its size is
 * checked against a limit before anything is allocated, and it is read incrementally
 * into one buffer of at most that size. */
#ifndef LW_INPUT_FILE_H
#define LW_INPUT_FILE_H

#include <stddef.h>

#include "lw_error.h"

/* Limits (README.md, "Exit codes and errors"). */
#define LW_CASE_FILE_MAX_BYTES ((size_t)4 << 20)      /* case files: 4 MiB */
#define LW_MESH_FILE_MAX_BYTES ((size_t)256 << 20)    /* Gmsh meshes: 256 MiB */
#define LW_MEASURED_FILE_MAX_BYTES ((size_t)16 << 20) /* measured tables: 16 MiB */

/* Read the whole of path (what = "case file", "mesh", ... for the messages) into *text
 * (NUL-terminated, lw_free it) of *length bytes.  LW_EIO when it cannot be opened or read
 * or is not a regular file, LW_EINVAL when it exceeds max_bytes, LW_ENOMEM. */
int lw_input_read(const char *path, size_t max_bytes, const char *what, char **text,
                  size_t *length, lw_error *err);

/* A whole-file reader: path read as lw_input_read does, then parsed into out by
 * parse(out, text, length, path, err); the text is freed either way.  The table readers
 * (lw_measured_read, lw_climate_read) are this with their own parser. */
typedef int (*lw_input_parse_fn)(void *out, const char *text, size_t length, const char *name,
                                 lw_error *err);
int lw_input_read_parsed(const char *path, size_t max_bytes, const char *what,
                         lw_input_parse_fn parse, void *out, lw_error *err);

#endif

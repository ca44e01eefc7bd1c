/* input_file.c: bounded reading of input files (see input_file.h). */
#include "input_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lw_alloc.h"

int lw_input_read(const char *path, size_t max_bytes, const char *what, char **text,
                  size_t *length, lw_error *err)
{
    *text = NULL;
    *length = 0;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return lw_fail(err, LW_EIO, "cannot open %s '%s': %s", what, path, strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0) {
        int e = errno;
        close(fd);
        return lw_fail(err, LW_EIO, "cannot read %s '%s': %s", what, path, strerror(e));
    }
    if (!S_ISREG(sb.st_mode)) {
        close(fd);
        return lw_fail(err, LW_EIO, "%s '%s' is not a regular file (%s): refused", what, path,
                       S_ISDIR(sb.st_mode)    ? "a folder"
                       : S_ISFIFO(sb.st_mode) ? "a FIFO"
                       : S_ISCHR(sb.st_mode) || S_ISBLK(sb.st_mode) ? "a device"
                                                                    : "not a plain file");
    }
    if ((unsigned long long)sb.st_size > (unsigned long long)max_bytes) {
        close(fd);
        return lw_fail(err, LW_EINVAL, "%s '%s' is %lld bytes; at most %zu bytes (%zu MiB) are read",
                       what, path, (long long)sb.st_size, max_bytes, max_bytes >> 20);
    }
    /* the size may change while it is read: grow, but never past the limit */
    size_t cap = (size_t)sb.st_size + 1, n = 0;
    char *buf = lw_malloc(cap);
    if (!buf) {
        close(fd);
        return lw_fail(err, LW_ENOMEM, "out of memory reading %s '%s' (%zu bytes)", what, path,
                       cap);
    }
    for (;;) {
        if (n + 1 >= cap) {
            /* the buffer is full: the end of the file, or it grew since fstat */
            char probe;
            ssize_t more;
            while ((more = read(fd, &probe, 1)) < 0 && errno == EINTR)
                ;
            if (more == 0)
                break;
            if (more < 0 || n + 1 > max_bytes) {
                int e = errno;
                lw_free(buf);
                close(fd);
                if (more < 0)
                    return lw_fail(err, LW_EIO, "error reading %s '%s': %s", what, path,
                                   strerror(e));
                return lw_fail(err, LW_EINVAL, "%s '%s' grew past %zu bytes while it was read",
                               what, path, max_bytes);
            }
            size_t bigger_cap = cap * 2 > max_bytes + 1 ? max_bytes + 2 : cap * 2;
            char *bigger = lw_realloc(buf, bigger_cap);
            if (!bigger) {
                lw_free(buf);
                close(fd);
                return lw_fail(err, LW_ENOMEM, "out of memory reading %s '%s'", what, path);
            }
            buf = bigger;
            cap = bigger_cap;
            buf[n++] = probe;
            continue;
        }
        ssize_t got = read(fd, buf + n, cap - 1 - n);
        if (got < 0) {
            if (errno == EINTR)
                continue;
            int e = errno;
            lw_free(buf);
            close(fd);
            return lw_fail(err, LW_EIO, "error reading %s '%s': %s", what, path, strerror(e));
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    close(fd);
    if (n > max_bytes) {
        lw_free(buf);
        return lw_fail(err, LW_EINVAL, "%s '%s' is larger than %zu bytes", what, path, max_bytes);
    }
    buf[n] = '\0';
    *text = buf;
    *length = n;
    return LW_OK;
}

int lw_input_read_parsed(const char *path, size_t max_bytes, const char *what,
                         lw_input_parse_fn parse, void *out, lw_error *err)
{
    char *text = NULL;
    size_t n = 0;
    LW_TRY(lw_input_read(path, max_bytes, what, &text, &n, err));
    int st = parse(out, text, n, path, err);
    lw_free(text);
    return st;
}

/* output_set.c: a run's outputs as one unit (see output_set.h).
 *
 * Invariants (kept in this order by lw_output_run):
 *  1. Before anything is computed, DIR is checked: absent, an empty folder, or a folder
 *     whose every entry its manifest names.  Anything else is refused, so leeward never
 *     removes a file it did not write.
 *  2. The staging folder PARENT/.BASE.leeward-new.XXXXXX (mkdtemp, mode 0700 until the
 *     swap) is registered for the signal handler before the command starts; the handler
 *     removes it with system calls only (open, getdents64, unlinkat).
 *  3. DIR itself is created or changed only by the swap, with SIGINT, SIGTERM and SIGHUP
 *     blocked: exchange (or DIR -> DIR.previous, staging -> DIR), then the old set is
 *     removed entry by entry from its manifest.
 *  4. Parent folders created for DIR are removed again when the run fails. */
#define _GNU_SOURCE /* renameat2, syscall */
#include "output_set.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "input_file.h"
#include "lw_alloc.h"

#define PATH_CAP 4096
#define MAX_CREATED 32
#define MANIFEST_MAX_BYTES (1u << 20)

/* ---------------------------------------------------------------- signal-visible state */

/* Other threads (OpenBLAS's workers start before main) may take a signal while the main
 * thread holds them blocked: during the commit the handler only records it. */
enum { PHASE_IDLE = 0, PHASE_STAGING = 1, PHASE_DONE = 2, PHASE_COMMIT = 3 };
static volatile sig_atomic_t g_phase = PHASE_IDLE;
static volatile sig_atomic_t g_pending_signal = 0;
static char g_staging[PATH_CAP];
static char g_dir[PATH_CAP];
static char g_parent[PATH_CAP];
static int g_created_len[MAX_CREATED]; /* prefixes of g_parent that this run created */
static volatile sig_atomic_t g_n_created = 0;

struct lw_dirent64 {
    uint64_t d_ino;
    int64_t d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[];
};

/* Remove name (below parent_fd) and everything in it; only system calls, so a signal
 * handler may call it.  Entries may be removed while the folder is read: repeat the scan
 * until a pass finds nothing. */
static int rm_tree_at(int parent_fd, const char *name, int depth)
{
    if (depth > 32)
        return -1;
    int fd = openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return unlinkat(parent_fd, name, 0);
    _Alignas(8) char buf[2048];
    for (int pass = 0; pass < 64; ++pass) {
        int seen = 0, removed = 0;
        lseek(fd, 0, SEEK_SET);
        long n;
        while ((n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0) {
            for (long off = 0; off < n;) {
                struct lw_dirent64 *e = (struct lw_dirent64 *)(void *)(buf + off);
                off += e->d_reclen;
                const char *d = e->d_name;
                if (d[0] == '.' && (d[1] == '\0' || (d[1] == '.' && d[2] == '\0')))
                    continue;
                seen++;
                if (e->d_type == DT_DIR) {
                    if (rm_tree_at(fd, d, depth + 1) == 0)
                        removed++;
                } else if (unlinkat(fd, d, 0) == 0) {
                    removed++;
                } else if (errno == EISDIR && rm_tree_at(fd, d, depth + 1) == 0) {
                    removed++;
                }
            }
        }
        if (!seen || !removed)
            break;
    }
    close(fd);
    return unlinkat(parent_fd, name, AT_REMOVEDIR);
}

static void remove_created_parents(void)
{
    char path[PATH_CAP];
    for (int i = (int)g_n_created - 1; i >= 0; --i) {
        int len = g_created_len[i];
        memcpy(path, g_parent, (size_t)len);
        path[len] = '\0';
        rmdir(path);
    }
    g_n_created = 0;
}

int lw_output_set_signal_cleanup(int sig)
{
    int phase = g_phase;
    if (phase == PHASE_COMMIT) {
        g_pending_signal = sig;
        return 3;
    }
    if (phase == PHASE_STAGING) {
        /* the main thread may still be writing into it: repeat until it is gone */
        for (int attempt = 0; attempt < 20; ++attempt)
            if (rm_tree_at(AT_FDCWD, g_staging, 0) == 0 || errno == ENOENT)
                break;
        remove_created_parents();
        g_phase = PHASE_IDLE;
        return 1;
    }
    return phase == PHASE_DONE ? 2 : 0;
}

int lw_output_set_pending_signal(void) { return g_pending_signal; }

const char *lw_output_set_dir(void) { return g_dir; }

static void block_signals(sigset_t *old)
{
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    sigaddset(&s, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &s, old);
}

static void restore_signals(const sigset_t *old) { pthread_sigmask(SIG_SETMASK, old, NULL); }

/* ---------------------------------------------------------------- entry lists */

/* Relative paths of a folder's entries, folders with a trailing '/', parents before
 * their contents; one NUL-terminated string after the other. */
typedef struct entry_list {
    char *text;
    size_t len, cap;
    int n;
} entry_list;

static int list_add(entry_list *l, const char *rel)
{
    size_t need = strlen(rel) + 1;
    if (l->len + need > l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 4096;
        while (cap < l->len + need)
            cap *= 2;
        char *t = lw_realloc(l->text, cap);
        if (!t)
            return LW_ENOMEM;
        l->text = t;
        l->cap = cap;
    }
    memcpy(l->text + l->len, rel, need);
    l->len += need;
    l->n++;
    return LW_OK;
}

static int list_has(const entry_list *l, const char *rel)
{
    for (size_t off = 0; off < l->len; off += strlen(l->text + off) + 1)
        if (!strcmp(l->text + off, rel))
            return 1;
    return 0;
}

static void list_free(entry_list *l)
{
    lw_free(l->text);
    memset(l, 0, sizeof *l);
}

/* Every entry below root (relative to it), the manifest itself left out. */
static int list_tree(const char *root, const char *rel, entry_list *l, int depth, lw_error *err)
{
    char path[PATH_CAP];
    if (snprintf(path, sizeof path, "%s%s%s", root, *rel ? "/" : "", rel) >= (int)sizeof path)
        return lw_fail(err, LW_EINVAL, "output path too long: '%s'", root);
    if (depth > 16)
        return lw_fail(err, LW_EIO, "output folder '%s' is nested deeper than 16 levels", root);
    DIR *d = opendir(path);
    if (!d)
        return lw_fail(err, LW_EIO, "cannot read output folder '%s': %s", path, strerror(errno));
    int st = LW_OK;
    struct dirent *e;
    while (st == LW_OK && (e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        if (!*rel && !strcmp(e->d_name, LW_OUTPUT_MANIFEST))
            continue;
        char sub[PATH_CAP], entry_path[PATH_CAP];
        if (snprintf(sub, sizeof sub, "%s%s%s", rel, *rel ? "/" : "", e->d_name) >=
                (int)sizeof sub ||
            snprintf(entry_path, sizeof entry_path, "%s/%s", root, sub) >= (int)sizeof entry_path) {
            st = lw_fail(err, LW_EINVAL, "output path too long in '%s'", root);
            break;
        }
        struct stat sb;
        if (lstat(entry_path, &sb) != 0) {
            st = lw_fail(err, LW_EIO, "cannot read '%s': %s", entry_path, strerror(errno));
            break;
        }
        for (const char *p = e->d_name; *p; ++p)
            if ((unsigned char)*p < 0x20 || *p == 0x7f) {
                st = lw_fail(err, LW_EIO, "output folder '%s' holds a name with a control character",
                             root);
                break;
            }
        if (st < 0)
            break;
        if (S_ISDIR(sb.st_mode)) {
            char with_slash[PATH_CAP + 1];
            snprintf(with_slash, sizeof with_slash, "%s/", sub);
            st = list_add(l, with_slash);
            if (st < 0)
                st = lw_fail(err, LW_ENOMEM, "out of memory listing the output folder");
            else
                st = list_tree(root, sub, l, depth + 1, err);
        } else {
            st = list_add(l, sub);
            if (st < 0)
                st = lw_fail(err, LW_ENOMEM, "out of memory listing the output folder");
        }
    }
    closedir(d);
    return st;
}

/* The manifest of an existing output folder: its entry list (empty when the folder is
 * empty); refuses a folder holding anything its manifest does not name. */
static int check_old_set(const char *dir, entry_list *old, lw_error *err)
{
    entry_list found = {0};
    int st = list_tree(dir, "", &found, 0, err);
    if (st < 0) {
        list_free(&found);
        return st;
    }
    char manifest[PATH_CAP + 32];
    snprintf(manifest, sizeof manifest, "%s/%s", dir, LW_OUTPUT_MANIFEST);
    struct stat sb;
    int has_manifest = lstat(manifest, &sb) == 0;
    if (found.n == 0 && !has_manifest) {
        list_free(&found);
        return LW_OK; /* an empty folder */
    }
    char *text = NULL;
    size_t len = 0;
    if (has_manifest) {
        st = lw_input_read(manifest, MANIFEST_MAX_BYTES, "output manifest", &text, &len, err);
        if (st < 0) {
            list_free(&found);
            return st;
        }
        /* lines after the comment: one entry each */
        for (size_t a = 0; a < len;) {
            size_t b = a;
            while (b < len && text[b] != '\n')
                b++;
            text[b < len ? b : len] = '\0';
            if (text[a] && text[a] != '#' && list_add(old, text + a) < 0) {
                lw_free(text);
                list_free(&found);
                return lw_fail(err, LW_ENOMEM, "out of memory reading the output manifest");
            }
            a = b + 1;
        }
        lw_free(text);
    }
    for (size_t off = 0; off < found.len; off += strlen(found.text + off) + 1) {
        const char *rel = found.text + off;
        if (has_manifest && list_has(old, rel))
            continue;
        char shown[64];
        snprintf(shown, sizeof shown, "%s", rel);
        st = lw_fail(err, LW_EIO,
                     "output folder '%s' holds '%s'%s, which %s: leeward replaces the output "
                     "folder as a whole (README.md, 'Output files'), so give a new or empty "
                     "folder",
                     dir, shown, strlen(rel) > 63 ? "..." : "",
                     has_manifest ? "its manifest " LW_OUTPUT_MANIFEST " does not name"
                                  : "leeward did not write (no " LW_OUTPUT_MANIFEST ")");
        break;
    }
    list_free(&found);
    return st;
}

/* Remove an old set named by its manifest list from root (children first), then root.
 * Returns 0 when root is gone. */
static int remove_old_set(const char *root, const entry_list *old)
{
    /* the list has parents first: walk it backwards */
    const char **rels = lw_malloc((size_t)(old->n > 0 ? old->n : 1) * sizeof *rels);
    if (!rels)
        return rm_tree_at(AT_FDCWD, root, 0) == 0 ? 0 : -1; /* only manifest entries were seen */
    int n = 0;
    for (size_t off = 0; off < old->len; off += strlen(old->text + off) + 1)
        rels[n++] = old->text + off;
    char path[PATH_CAP * 2];
    for (int i = n - 1; i >= 0; --i) {
        size_t l = strlen(rels[i]);
        snprintf(path, sizeof path, "%s/%s", root, rels[i]);
        if (l > 0 && rels[i][l - 1] == '/')
            rmdir(path);
        else
            unlink(path);
    }
    lw_free(rels);
    snprintf(path, sizeof path, "%s/%s", root, LW_OUTPUT_MANIFEST);
    unlink(path);
    return rmdir(root);
}

/* ---------------------------------------------------------------- the run */

static int write_manifest(const char *staging, lw_error *err)
{
    entry_list l = {0};
    int st = list_tree(staging, "", &l, 0, err);
    if (st < 0) {
        list_free(&l);
        return st;
    }
    char path[PATH_CAP + 32];
    snprintf(path, sizeof path, "%s/%s", staging, LW_OUTPUT_MANIFEST);
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
        list_free(&l);
        return lw_fail(err, LW_EIO, "cannot write the output manifest: %s", strerror(errno));
    }
    static const char head[] = "# leeward output set: every entry of this folder, written by "
                               "one run; leeward replaces the folder as a whole\n";
    int bad = write(fd, head, sizeof head - 1) != (ssize_t)(sizeof head - 1);
    for (size_t off = 0; !bad && off < l.len;) {
        size_t n = strlen(l.text + off);
        l.text[off + n] = '\n';
        ssize_t w = write(fd, l.text + off, n + 1);
        l.text[off + n] = '\0';
        bad = w != (ssize_t)(n + 1);
        off += n + 1;
    }
    int e = errno;
    if (!bad && fsync(fd) != 0) {
        bad = 1;
        e = errno;
    }
    if (close(fd) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    list_free(&l);
    if (bad)
        return lw_fail(err, LW_EIO, "writing the output manifest failed: %s (disk full?)",
                       strerror(e));
    return LW_OK;
}

static void fsync_dir(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
}

/* Replace every occurrence of `from` in the message by `to`. */
static void message_replace(lw_error *err, const char *from, const char *to)
{
    size_t nf = strlen(from);
    if (!err || !nf)
        return;
    char out[sizeof err->message];
    size_t o = 0;
    const char *p = err->message;
    while (*p && o + 1 < sizeof out) {
        if (!strncmp(p, from, nf)) {
            size_t nt = strlen(to);
            if (o + nt >= sizeof out)
                break;
            memcpy(out + o, to, nt);
            o += nt;
            p += nf;
        } else {
            out[o++] = *p++;
        }
    }
    out[o] = '\0';
    memcpy(err->message, out, sizeof out);
}

/* mkdir -p of the parent folder, remembering which levels this run created. */
static int make_parents(lw_error *err)
{
    g_n_created = 0;
    size_t n = strlen(g_parent);
    char path[PATH_CAP];
    memcpy(path, g_parent, n + 1);
    for (size_t i = 1; i <= n; ++i) {
        if (path[i] != '/' && path[i] != '\0')
            continue;
        char keep = path[i];
        path[i] = '\0';
        struct stat sb;
        if (stat(path, &sb) != 0) {
            if (mkdir(path, 0777) == 0) {
                if (g_n_created < MAX_CREATED)
                    g_created_len[g_n_created++] = (int)i;
            } else if (errno != EEXIST) {
                return lw_fail(err, LW_EIO, "cannot create output directory '%s': %s", path,
                               strerror(errno));
            }
        } else if (!S_ISDIR(sb.st_mode)) {
            return lw_fail(err, LW_EIO, "cannot create output directory below '%s': %s", path,
                           strerror(ENOTDIR));
        }
        path[i] = keep;
    }
    return LW_OK;
}

/* DIR without trailing slashes, "." and ".." resolved; parent and base split. */
static int split_dir(const char *dir, char *base, size_t base_size, lw_error *err)
{
    char path[PATH_CAP];
    if (!dir || !*dir)
        return lw_fail(err, LW_EINVAL, "no output directory given (use -o DIR)");
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
        return lw_fail(err, LW_EINVAL, "output directory path too long");
    size_t n = strlen(path);
    while (n > 1 && path[n - 1] == '/')
        path[--n] = '\0';
    const char *slash = strrchr(path, '/');
    const char *last = slash ? slash + 1 : path;
    struct stat sb;
    int is_link = lstat(path, &sb) == 0 && S_ISLNK(sb.st_mode);
    if (!strcmp(last, ".") || !strcmp(last, "..") || is_link) {
        /* the folder it names (a symbolic link: the folder it points at) */
        char real[PATH_MAX];
        if (!realpath(path, real))
            return lw_fail(err, LW_EIO, "cannot resolve output directory '%s': %s", dir,
                           strerror(errno));
        snprintf(path, sizeof path, "%s", real);
        n = strlen(path);
        slash = strrchr(path, '/');
        last = slash ? slash + 1 : path;
    }
    if (!strcmp(path, "/"))
        return lw_fail(err, LW_EINVAL, "the output directory cannot be '/'");
    snprintf(g_dir, sizeof g_dir, "%s", path);
    if (slash == path)
        snprintf(g_parent, sizeof g_parent, "/");
    else if (slash)
        snprintf(g_parent, sizeof g_parent, "%.*s", (int)(slash - path), path);
    else
        snprintf(g_parent, sizeof g_parent, ".");
    if (snprintf(base, base_size, "%s", last) >= (int)base_size)
        return lw_fail(err, LW_EINVAL, "output directory name too long");
    return LW_OK;
}

/* Swap the staging folder in for g_dir; the old set (if any) ends at *old_root. */
static int swap_in(int dir_exists, char *old_root, size_t old_size, lw_error *err)
{
    old_root[0] = '\0';
    if (!dir_exists) {
        if (rename(g_staging, g_dir) == 0)
            return LW_OK;
        if (errno != EEXIST && errno != ENOTEMPTY)
            return lw_fail(err, LW_EIO, "cannot move the outputs into place as '%s': %s", g_dir,
                           strerror(errno));
        /* DIR appeared meanwhile: exchange with it like any old set */
    }
    if (renameat2(AT_FDCWD, g_staging, AT_FDCWD, g_dir, RENAME_EXCHANGE) == 0) {
        snprintf(old_root, old_size, "%s", g_staging);
        return LW_OK;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        return lw_fail(err, LW_EIO, "cannot swap the new outputs in for '%s': %s", g_dir,
                       strerror(errno));
    /* no exchange on this file system: the previous set waits as DIR.previous */
    char previous[PATH_CAP + 16];
    snprintf(previous, sizeof previous, "%s.previous", g_dir);
    if (rename(g_dir, previous) != 0)
        return lw_fail(err, LW_EIO,
                       "cannot move the previous outputs aside to '%s': %s (remove it if it is "
                       "left from an interrupted run)",
                       previous, strerror(errno));
    if (rename(g_staging, g_dir) != 0) {
        int e = errno;
        rename(previous, g_dir);
        return lw_fail(err, LW_EIO, "cannot move the outputs into place as '%s': %s", g_dir,
                       strerror(e));
    }
    snprintf(old_root, old_size, "%s", previous);
    return LW_OK;
}

int lw_output_run(lw_command_fn cmd, const lw_case *c, const lw_cli_options *o, char *note,
                  size_t note_size, lw_error *err)
{
    if (note && note_size)
        note[0] = '\0';
    char base[NAME_MAX + 1];
    g_dir[0] = '\0';
    LW_TRY(split_dir(o->out_dir, base, sizeof base, err));
    char shown[PATH_CAP];
    snprintf(shown, sizeof shown, "%s", o->out_dir);

    /* 1. DIR: absent, empty or a complete leeward set */
    entry_list old = {0};
    struct stat sb;
    int dir_exists = stat(g_dir, &sb) == 0;
    if (dir_exists) {
        if (!S_ISDIR(sb.st_mode))
            return lw_fail(err, LW_EIO, "output path '%s' is not a directory", shown);
        if (access(g_dir, W_OK | X_OK) != 0)
            return lw_fail(err, LW_EIO, "output directory '%s' is not writable: %s", shown,
                           strerror(errno));
        int st = check_old_set(g_dir, &old, err);
        if (st < 0) {
            list_free(&old);
            return st;
        }
    }

    /* 2. the staging folder, registered for the signal handler */
    sigset_t saved;
    block_signals(&saved);
    int st = make_parents(err);
    if (st == LW_OK &&
        snprintf(g_staging, sizeof g_staging, "%s/.%s.leeward-new.XXXXXX", g_parent, base) >=
            (int)sizeof g_staging)
        st = lw_fail(err, LW_EINVAL, "output directory path too long");
    if (st == LW_OK && !mkdtemp(g_staging))
        st = lw_fail(err, LW_EIO, "cannot create the output folder '%s' (staging beside it): %s",
                     shown, strerror(errno));
    if (st < 0) {
        remove_created_parents();
        restore_signals(&saved);
        list_free(&old);
        return st;
    }
    g_phase = PHASE_STAGING;
    restore_signals(&saved);

    lw_cli_options staged = *o;
    staged.out_dir = g_staging;
    staged.out_dir_shown = shown;
    st = cmd(c, &staged, err);

    /* 3. the swap, signals held until it is complete */
    block_signals(&saved);
    g_phase = PHASE_COMMIT;
    if (st == LW_OK)
        st = write_manifest(g_staging, err);
    if (st == LW_OK) {
        mode_t mask = umask(0);
        umask(mask);
        if (chmod(g_staging, 0777 & ~mask) != 0)
            st = lw_fail(err, LW_EIO, "cannot set the mode of '%s': %s", shown, strerror(errno));
    }
    char old_root[PATH_CAP + 16] = "";
    if (st == LW_OK) {
        fsync_dir(g_staging);
        st = swap_in(dir_exists, old_root, sizeof old_root, err);
    }
    if (st < 0) {
        message_replace(err, g_staging, shown);
        rm_tree_at(AT_FDCWD, g_staging, 0);
        remove_created_parents();
        g_phase = PHASE_IDLE;
        restore_signals(&saved);
        list_free(&old);
        return st;
    }
    fsync_dir(g_parent);
    /* PHASE_COMMIT holds until the old set is gone: the signals are blocked in this thread
     * only, so another thread (a worker, OpenBLAS's) may take one now, and its handler must
     * not _exit while the old set is half removed (that left a staging-named folder with part
     * of the previous outputs). */
    g_n_created = 0;
    if (old_root[0] && remove_old_set(old_root, &old) != 0 && note && note_size) {
        /* something not in the old manifest appeared during the run: keep it */
        char previous[PATH_CAP + 16];
        snprintf(previous, sizeof previous, "%s.previous", g_dir);
        if (strcmp(old_root, previous) != 0 && rename(old_root, previous) == 0)
            snprintf(old_root, sizeof old_root, "%s", previous);
        snprintf(note, note_size,
                 "the previous outputs held files added during the run; they were kept in '%s'",
                 old_root);
    }
    g_phase = PHASE_DONE;
    list_free(&old);
    restore_signals(&saved);
    return LW_OK;
}

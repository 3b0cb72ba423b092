/* outfile.c — where an output file's bytes go (see outfile.h). */
#define _XOPEN_SOURCE 700 /* realpath, fchmod: X/Open beside the POSIX 2008 baseline */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_LINKS 40 /* as the kernel's limit on links followed in one lookup */

static char *join(const char *dir, const char *base)
{
    size_t a = strlen(dir), b = strlen(base);
    char *s = malloc(a + b + 2);
    if (s) {
        memcpy(s, dir, a);
        s[a] = '/';
        memcpy(s + a + 1, base, b + 1);
    }
    return s;
}

/* The directory part of p ("." when none), newly allocated. */
static char *dir_of(const char *p)
{
    const char *slash = strrchr(p, '/');
    if (!slash)
        return strdup(".");
    if (slash == p)
        return strdup("/");
    size_t n = (size_t)(slash - p);
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, p, n);
        d[n] = '\0';
    }
    return d;
}

static const char *base_of(const char *p)
{
    const char *slash = strrchr(p, '/');
    return slash ? slash + 1 : p;
}

/* What a link points to, newly allocated (relative targets made relative to
 * the link's directory). NULL with errno set on failure. */
static char *follow(const char *link, const struct stat *st)
{
    size_t cap = (size_t)st->st_size + 1;
    if (cap < 256)
        cap = 256;
    for (;;) {
        char *buf = malloc(cap);
        if (!buf)
            return NULL;
        ssize_t n = readlink(link, buf, cap);
        if (n < 0) {
            free(buf);
            return NULL;
        }
        if ((size_t)n < cap) {
            buf[n] = '\0';
            if (buf[0] == '/')
                return buf;
            char *dir = dir_of(link);
            char *full = dir ? join(dir, buf) : NULL;
            free(dir);
            free(buf);
            return full;
        }
        free(buf);
        cap *= 2;
    }
}

static vs_status oom(vs_error *err) { return vs_error_set(err, VS_ERR_MEMORY, "out of memory"); }

/* Follow links from path to the name finally written; *st holds its lstat
 * (st_mode 0 when it does not exist). */
static vs_status resolve_links(const char *path, char **out, struct stat *st, vs_error *err)
{
    char *cur = strdup(path);
    if (!cur)
        return oom(err);
    for (int hops = 0;; hops++) {
        if (lstat(cur, st) != 0) {
            if (errno != ENOENT) {
                int e = errno;
                free(cur);
                return vs_error_set(err, VS_ERR_IO, "cannot write '%s': %s", path, strerror(e));
            }
            memset(st, 0, sizeof *st);
            break;
        }
        if (!S_ISLNK(st->st_mode))
            break;
        if (hops >= MAX_LINKS) {
            free(cur);
            return vs_error_set(err, VS_ERR_IO, "cannot write '%s': %s", path, strerror(ELOOP));
        }
        char *next = follow(cur, st);
        int e = errno;
        free(cur);
        if (!next)
            return vs_error_set(err, VS_ERR_IO, "cannot write '%s': %s", path, strerror(e));
        cur = next;
    }
    *out = cur;
    return VS_OK;
}

/* The real directory of name + its base: the canonical target. */
static vs_status canonical(const char *path, const char *name, char **out, vs_error *err)
{
    const char *base = base_of(name);
    if (base[0] == '\0' || strcmp(base, ".") == 0 || strcmp(base, "..") == 0)
        return vs_error_set(err, VS_ERR_IO, "cannot write '%s': it names a directory", path);
    char *dir = dir_of(name);
    if (!dir)
        return oom(err);
    char *real = realpath(dir, NULL);
    int e = errno;
    if (!real) {
        vs_status s = vs_error_set(err, VS_ERR_IO, "cannot write '%s': directory '%s': %s", path, dir,
                                   strerror(e));
        free(dir);
        return s;
    }
    free(dir);
    *out = strcmp(real, "/") == 0 ? join("", base) : join(real, base);
    free(real);
    return *out ? VS_OK : oom(err);
}

/* A fresh temporary file beside target, created empty with O_EXCL. */
static vs_status make_temp(vs_outfile *o, const char *path, const struct stat *st, vs_error *err)
{
    static unsigned counter = 0;
    for (int attempt = 0; attempt < 100; attempt++) {
        unsigned k = ++counter;
        size_t n = strlen(o->target) + 48;
        char *tmp = malloc(n);
        if (!tmp)
            return oom(err);
        snprintf(tmp, n, "%s.tmp%ld-%u", o->target, (long)getpid(), k);
        int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd < 0 && errno == ENAMETOOLONG) {
            /* the name plus the suffix is too long: a short name in the same directory */
            char *dir = dir_of(o->target);
            if (dir)
                snprintf(tmp, n, "%s/.vehsim-tmp%ld-%u", dir, (long)getpid(), k);
            free(dir);
            fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
        }
        if (fd < 0) {
            int e = errno;
            free(tmp);
            if (e == EEXIST)
                continue;
            return vs_error_set(err, VS_ERR_IO, "cannot write '%s': %s", path, strerror(e));
        }
        if (S_ISREG(st->st_mode))
            (void)fchmod(fd, st->st_mode & 07777); /* the replacement keeps the old permissions */
        close(fd);
        o->write = tmp;
        return VS_OK;
    }
    return vs_error_set(err, VS_ERR_IO, "cannot write '%s': no free temporary name", path);
}

vs_status vs_outfile_begin(vs_outfile *o, const char *path, vs_error *err)
{
    memset(o, 0, sizeof *o);
    if (!path || !path[0])
        return vs_error_set(err, VS_ERR_INPUT, "output file name is empty");
    char *name = NULL;
    struct stat st;
    vs_status s = resolve_links(path, &name, &st, err);
    if (s != VS_OK)
        return s;
    s = canonical(path, name, &o->target, err);
    free(name);
    if (s != VS_OK)
        return s;
    if (st.st_mode != 0 && S_ISDIR(st.st_mode)) {
        vs_outfile_abort(o);
        return vs_error_set(err, VS_ERR_IO, "cannot write '%s': it is a directory", path);
    }
    if (st.st_mode != 0 && !S_ISREG(st.st_mode)) {
        /* a FIFO or device: written in place, never replaced */
        o->write = strdup(o->target);
        if (!o->write) {
            vs_outfile_abort(o);
            return oom(err);
        }
        return VS_OK;
    }
    o->atomic = 1;
    s = make_temp(o, path, &st, err);
    if (s != VS_OK)
        vs_outfile_abort(o);
    return s;
}

vs_status vs_outfile_commit(vs_outfile *o, vs_error *err)
{
    vs_status s = VS_OK;
    if (o->atomic && rename(o->write, o->target) != 0) {
        s = vs_error_set(err, VS_ERR_IO, "cannot move the output onto '%s': %s", o->target,
                         strerror(errno));
        (void)remove(o->write);
    }
    o->atomic = 0;
    vs_outfile_abort(o);
    return s;
}

void vs_outfile_abort(vs_outfile *o)
{
    if (o->atomic && o->write)
        (void)remove(o->write);
    free(o->target);
    free(o->write);
    memset(o, 0, sizeof *o);
}

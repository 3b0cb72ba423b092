/* outfile.h — writing an output file so that a reader never sees half of it,
 * without replacing what the path names by something else.
 *
 * The usual "write a temporary file, rename it onto the name" is atomic, but
 * rename replaces the directory entry itself: a symbolic link would become a
 * regular file (its target left stale) and a device node or FIFO would be
 * destroyed (run:csv("/dev/full") as root replaced the machine's /dev/full).
 * So vs_outfile_begin first finds what the path names:
 *
 *   - symbolic links are followed (also dangling ones, to the file they
 *     would create) to the real target, whose directory is resolved with
 *     realpath: the temporary file goes beside the TARGET and the rename
 *     replaces the target, so the link stays a link;
 *   - a new name or an existing regular file is written atomically: a fresh
 *     temporary file beside it (O_EXCL; an existing file's permission bits
 *     are kept), renamed onto it by vs_outfile_commit;
 *   - an existing FIFO, character or block device (anything that is not a
 *     regular file, a directory or a link) is written DIRECTLY: it cannot be
 *     replaced atomically, and replacing it would destroy it;
 *   - a directory, a path ending in '/', a link loop and a missing
 *     directory are refused.
 *
 * Usage: begin; write the bytes to o.write (open it for writing, which
 * truncates); on success commit, on failure abort (removes the temporary
 * file). Errors name the path as given. */
#ifndef VS_OUTFILE_H
#define VS_OUTFILE_H

#include "error.h"

typedef struct vs_outfile {
    char *target; /* the file that ends up written (links resolved)          */
    char *write;  /* where to write now: the temporary file, or target itself */
    int atomic;   /* 1: write is a temporary file that commit renames         */
} vs_outfile;

vs_status vs_outfile_begin(vs_outfile *o, const char *path, vs_error *err);

/* Rename the temporary file onto the target (nothing to do for a direct
 * write); frees o's names. On failure the temporary file is removed. */
vs_status vs_outfile_commit(vs_outfile *o, vs_error *err);

/* Remove the temporary file (an atomic write) and free o's names. */
void vs_outfile_abort(vs_outfile *o);

#endif

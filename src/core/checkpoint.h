/* checkpoint.h — sealed rows of a study's checkpoint (history.csv, sweep.csv).
 *
 * A study appends one CSV row per evaluation and the file is also what a
 * resumed study answers points from, so a row must be exactly what was
 * written. Each row ends in a seal: a last cell of 16 lowercase hex digits,
 * the FNV-1a 64-bit hash of every byte before the comma that precedes it.
 * An edited digit anywhere in the row no longer verifies.
 *
 * vs_checkpoint_read() takes the whole file and a layout (which cells hold the
 * exact X, F and constraint values, written as C99 hex floats, "%a"), checks
 * the header line, every seal, the evaluation counter and every number, and
 * returns the values. A final line without its '\n' is a write that stopped
 * mid-row (the process was killed or the disk filled): it is dropped and
 * reported (cut = 1, keep = bytes up to the last complete row) so that the
 * caller can truncate the file and resume; anything else that does not verify
 * is refused with the file, the line and what is wrong. */
#ifndef VS_CHECKPOINT_H
#define VS_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"

#define VS_CHECKPOINT_SEAL_LEN 16 /* hex digits of the seal cell */

/* FNV-1a, 64 bits, of len bytes. */
uint64_t vs_checkpoint_hash(const void *data, size_t len);

/* Write the seal of a row body (without its newline) into out[17]: 16 hex
 * digits and a terminating NUL. The sealed row is body + "," + out. */
void vs_checkpoint_seal(const char *body, size_t len, char out[VS_CHECKPOINT_SEAL_LEN + 1]);

typedef struct vs_checkpoint_layout {
    const char *header; /* the first line exactly (without '\n') */
    int counter;        /* 1: cell 1 is the evaluation number, 1, 2, 3, ... in order */
    int x_cell, n_x;    /* 1-based cell of the exact X: n_x hex floats, one space apart */
    int f_cell;         /* 1-based cell of F: one hex float */
    int g_cell, n_g;    /* cell of the exact constraint values (n_g of them; g_cell 0: none) */
} vs_checkpoint_layout;

typedef struct vs_checkpoint {
    size_t n;   /* rows that verified */
    double *x;  /* n * n_x */
    double *f;  /* n */
    double *g;  /* n * n_g (NULL when n_g == 0) */
    size_t keep; /* bytes of the text up to the end of the last complete row */
    int cut;     /* 1: a final line without '\n' was dropped */
} vs_checkpoint;

/* Read and verify the text of a checkpoint file called `name` (for messages).
 * An empty text, or one whose header line is cut, has no rows (n = 0). On
 * failure cp is empty (all NULL, n = 0) and err names the file and line:
 * VS_ERR_FORMAT for content that does not verify, VS_ERR_INPUT for a bad
 * layout, VS_ERR_MEMORY. */
vs_status vs_checkpoint_read(const char *text, size_t len, const char *name,
                             const vs_checkpoint_layout *layout, vs_checkpoint *cp,
                             vs_error *err);

void vs_checkpoint_free(vs_checkpoint *cp);

#endif

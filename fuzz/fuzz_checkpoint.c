/* fuzz_checkpoint.c — libFuzzer harness of the checkpoint reader
 * (vs_checkpoint_read: the sealed rows of history.csv and sweep.csv that a
 * resumed study answers points from).
 *
 * Input layout: byte 0 chooses the layout and a mode, the rest is the file.
 *   bits 0-1  n_x - 1 (1..4 design variables)
 *   bits 2-3  n_g (0..3 constraint values)
 *   bit 4     1: optimise's layout (evaluation, x_exact, F, g_exact, ...);
 *             0: sweep's (x_exact, F_exact, [g_exact], ...)
 *   bit 7     reseal: the harness appends the right seal to every line after
 *             the header first, so that the fuzzer reaches the cell parsers
 *             (a random seal never verifies)
 * The header is always "head".
 *
 * Promises checked: success gives n rows whose X are finite and whose F and g
 * are numbers (never NaN); keep is 0 or ends a line; the rows are exactly the
 * complete lines after the header (n = newlines before keep - 1); cut says
 * whether bytes after keep were dropped. Failure leaves the checkpoint empty
 * and gives a message naming the file and a line. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"

#define NAME "fuzz.csv"

static void require(int cond, const char *what, const char *detail)
{
    if (!cond) {
        fprintf(stderr, "fuzz_checkpoint: broken promise: %s (%s)\n", what, detail ? detail : "");
        abort();
    }
}

/* Every line after the first gets ",<seal>" appended; returns a new buffer. */
static char *reseal(const char *text, size_t len, size_t *out_len)
{
    size_t lines = 1;
    for (size_t i = 0; i < len; i++)
        lines += text[i] == '\n';
    char *out = malloc(len + lines * (VS_CHECKPOINT_SEAL_LEN + 1) + 1);
    if (!out)
        return NULL;
    size_t o = 0, start = 0, line = 0;
    for (size_t i = 0; i <= len; i++) {
        if (i == len || text[i] == '\n') {
            memcpy(out + o, text + start, i - start);
            o += i - start;
            if (line > 0 && i > start) {
                char seal[VS_CHECKPOINT_SEAL_LEN + 1];
                vs_checkpoint_seal(text + start, i - start, seal);
                out[o++] = ',';
                memcpy(out + o, seal, VS_CHECKPOINT_SEAL_LEN);
                o += VS_CHECKPOINT_SEAL_LEN;
            }
            if (i < len)
                out[o++] = '\n';
            start = i + 1;
            line++;
        }
    }
    *out_len = o;
    return out;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    uint8_t b = data[0];
    vs_checkpoint_layout lay = {.header = "head", .n_x = 1 + (b & 3), .n_g = (b >> 2) & 3};
    if (b & 0x10) {
        lay.counter = 1;
        lay.x_cell = 2;
        lay.f_cell = 3;
        lay.g_cell = 4;
    } else {
        lay.x_cell = 1;
        lay.f_cell = 2;
        lay.g_cell = lay.n_g ? 3 : 0;
    }
    const char *text = (const char *)data + 1;
    size_t len = size - 1;
    char *owned = NULL;
    if (b & 0x80) {
        owned = reseal(text, len, &len);
        if (!owned)
            return 0;
        text = owned;
    }
    vs_checkpoint cp;
    vs_error err = {0};
    vs_status s = vs_checkpoint_read(text, len, NAME, &lay, &cp, &err);
    if (s != VS_OK) {
        require(s == VS_ERR_FORMAT || s == VS_ERR_MEMORY, "a bad file is a format error", err.message);
        require(strstr(err.message, NAME) != NULL, "the message names the file", err.message);
        require(s == VS_ERR_MEMORY || strstr(err.message, " line ") != NULL, "and the line", err.message);
        require(cp.n == 0 && !cp.x && !cp.f && !cp.g, "a refused file gives no rows", NULL);
        free(owned);
        return 0;
    }
    require(cp.keep <= len, "keep within the text", NULL);
    require(cp.keep == 0 || text[cp.keep - 1] == '\n', "keep ends a line", NULL);
    require(cp.cut == (cp.keep < len), "cut says whether bytes were dropped", NULL);
    size_t newlines = 0;
    for (size_t i = 0; i < cp.keep; i++)
        newlines += text[i] == '\n';
    require(cp.n == (newlines ? newlines - 1 : 0), "one row per complete line after the header", NULL);
    for (size_t r = 0; r < cp.n; r++) {
        for (int k = 0; k < lay.n_x; k++)
            require(isfinite(cp.x[r * (size_t)lay.n_x + (size_t)k]), "X is finite", NULL);
        require(!isnan(cp.f[r]), "F is a number", NULL);
        for (int j = 0; j < lay.n_g; j++)
            require(!isnan(cp.g[r * (size_t)lay.n_g + (size_t)j]), "g is a number", NULL);
    }
    vs_checkpoint_free(&cp);
    free(owned);
    return 0;
}

#include "replay_main.h"

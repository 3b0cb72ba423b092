/* profile_text.h — the text / CSV road reader with column and unit choices.
 *
 * A profilometer export or a spreadsheet's CSV: one point a line, fields
 * separated by ';', ',' or a tab (the first of these a line holds, in that
 * order) or else by blanks; '#' starts a comment; blank lines are skipped.
 * The first content line may be a header naming the columns, each optionally
 * with its unit in brackets ("distance [m]; left [mm]"). Every data line has
 * the header's (or else the first data line's) number of columns.
 *
 * The x column and one height column, or two averaged (two wheel tracks), are
 * chosen by header name or by number; units scale them to metres. Anything
 * ambiguous (three columns and no choice) or malformed is an error naming the
 * file, the line, the column and the value. vs_profile_read_text (route.h) is
 * this reader with every option at its default. */
#ifndef VS_PROFILE_TEXT_H
#define VS_PROFILE_TEXT_H

#include "profile.h"

#define VS_TEXT_MAX_COLUMNS 64

typedef struct vs_profile_text_opts {
    const char *x_name; /* x column by header name, or NULL                          */
    int x_no;           /* ... or by number (1-based); 0 with no name = column 1       */
    int nz;             /* height columns chosen: 0 (default: the only other), 1 or 2 (mean) */
    const char *z_name[2]; /* each by header name, or NULL ...                         */
    int z_no[2];           /* ... or by number                                          */
    const char *track;  /* "left" | "right" | "mean" (columns named so, or 2 and 3) or NULL */
    const char *x_unit, *z_unit; /* "m", "cm", "mm", "um", "km"; NULL: header's, else m */
} vs_profile_text_opts;

/* The factor from `unit` to metres, or 0 when it is not a length unit. */
double vs_length_unit(const char *unit);

/* Parse buf (len bytes, not NUL-terminated) as the road file `name`; opts may
 * be NULL (all defaults). */
vs_status vs_profile_parse_text_opts(const char *buf, size_t len, const char *name,
                                     const vs_profile_text_opts *opts, vs_profile *out,
                                     vs_error *err);

/* Read the file at path and parse it as above. */
vs_status vs_profile_read_text_opts(const char *path, const vs_profile_text_opts *opts,
                                    vs_profile *out, vs_error *err);

#endif

/* run_bytes.c — a run's recorded data as bytes and back (see run_bytes.h).
 *
 * Layout: a header (magic, format version, the byte-order marker, the sizes
 * of the structs sent whole, the counts), the fixed per-run values, the
 * options, equilibrium and vehicle structs, the rows (n_out × row_len
 * doubles, instant-major as recorded), and an FNV-1a checksum of all that. */
#include "run_bytes.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const char MAGIC[8] = {'V', 'S', 'R', 'U', 'N', 0, 1, 0}; /* format 1 */
static const double ORDER_MARK = 1.0 + 0x1p-40;                   /* byte order and float format */

typedef struct {
    char magic[8];
    double order_mark;
    uint32_t size_vehicle, size_options, size_equilibrium, size_header;
    int32_t n_dof, n_axles, n_points, n_channels, row_len, diverged;
    uint64_t n_out, steps;
    double t_stopped;
    double t_past_end[VS_MAX_AXLES];
    double t_airborne[VS_MAX_AXLES];
    double point_body[VS_MAX_POINTS][2];
} header;

static size_t fixed_size(void)
{
    return sizeof(header) + sizeof(vs_sim_options) + sizeof(vs_equilibrium_result) +
           sizeof(vs_vehicle);
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t h = 1469598103934665603ULL;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

size_t vs_run_encoded_size(const vs_run *r)
{
    return fixed_size() + r->n_out * (size_t)r->row_len * sizeof(double) + sizeof(uint64_t);
}

vs_status vs_run_encode(const vs_run *r, unsigned char **bytes, size_t *len, vs_error *err)
{
    *bytes = NULL;
    *len = 0;
    size_t n = vs_run_encoded_size(r);
    unsigned char *b = malloc(n);
    if (!b)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for a run's %zu bytes", n);
    header h;
    memset(&h, 0, sizeof h); /* the padding too: the same run, the same bytes */
    memcpy(h.magic, MAGIC, sizeof MAGIC);
    h.order_mark = ORDER_MARK;
    h.size_vehicle = (uint32_t)sizeof(vs_vehicle);
    h.size_options = (uint32_t)sizeof(vs_sim_options);
    h.size_equilibrium = (uint32_t)sizeof(vs_equilibrium_result);
    h.size_header = (uint32_t)sizeof(header);
    h.n_dof = r->n_dof;
    h.n_axles = r->n_axles;
    h.n_points = r->n_points;
    h.n_channels = r->n_channels;
    h.row_len = r->row_len;
    h.diverged = r->diverged;
    h.n_out = r->n_out;
    h.steps = r->steps;
    h.t_stopped = r->t_stopped;
    memcpy(h.t_past_end, r->t_past_end, sizeof h.t_past_end);
    memcpy(h.t_airborne, r->t_airborne, sizeof h.t_airborne);
    memcpy(h.point_body, r->point_body, sizeof h.point_body);
    unsigned char *p = b;
    memcpy(p, &h, sizeof h), p += sizeof h;
    memcpy(p, &r->options, sizeof r->options), p += sizeof r->options;
    memcpy(p, &r->equilibrium, sizeof r->equilibrium), p += sizeof r->equilibrium;
    memcpy(p, &r->vehicle, sizeof r->vehicle), p += sizeof r->vehicle;
    size_t rows = r->n_out * (size_t)r->row_len * sizeof(double);
    if (rows)
        memcpy(p, r->rows, rows);
    p += rows;
    uint64_t sum = fnv1a(b, (size_t)(p - b));
    memcpy(p, &sum, sizeof sum);
    *bytes = b;
    *len = n;
    return VS_OK;
}

/* The header of the bytes, checked against this build and vehicle v. */
static vs_status read_header(const unsigned char *bytes, size_t len, const vs_vehicle *v, header *h,
                             vs_error *err)
{
    if (len < fixed_size() + sizeof(uint64_t))
        return vs_error_set(err, VS_ERR_FORMAT, "run bytes: %zu bytes, fewer than a run's header (%zu)",
                            len, fixed_size() + sizeof(uint64_t));
    memcpy(h, bytes, sizeof *h);
    if (memcmp(h->magic, MAGIC, sizeof MAGIC) != 0)
        return vs_error_set(err, VS_ERR_FORMAT, "run bytes: not a vehsim run (format 1)");
    if (h->order_mark != ORDER_MARK || h->size_vehicle != sizeof(vs_vehicle) ||
        h->size_options != sizeof(vs_sim_options) ||
        h->size_equilibrium != sizeof(vs_equilibrium_result) || h->size_header != sizeof(header))
        return vs_error_set(err, VS_ERR_FORMAT,
                            "run bytes: from a vehsim of another build or machine (struct sizes "
                            "%u/%u/%u, here %zu/%zu/%zu)",
                            (unsigned)h->size_vehicle, (unsigned)h->size_options,
                            (unsigned)h->size_equilibrium, sizeof(vs_vehicle),
                            sizeof(vs_sim_options), sizeof(vs_equilibrium_result));
    uint64_t sum;
    memcpy(&sum, bytes + len - sizeof sum, sizeof sum);
    if (sum != fnv1a(bytes, len - sizeof sum))
        return vs_error_set(err, VS_ERR_FORMAT, "run bytes: checksum mismatch (%zu bytes: cut or altered)",
                            len);
    if (h->n_axles != v->n_axles || h->n_points != v->n_points || h->n_dof != 2 + v->n_axles ||
        h->n_channels != vs_channel_count(v))
        return vs_error_set(err, VS_ERR_FORMAT,
                            "run bytes: a run of %d axles, %d points, %d channels; the vehicle %s has "
                            "%d axles, %d points, %d channels",
                            (int)h->n_axles, (int)h->n_points, (int)h->n_channels, v->name,
                            v->n_axles, v->n_points, vs_channel_count(v));
    size_t room = len - fixed_size() - sizeof sum;
    if (h->row_len <= 0 || room % ((size_t)h->row_len * sizeof(double)) != 0 ||
        room / ((size_t)h->row_len * sizeof(double)) != h->n_out)
        return vs_error_set(err, VS_ERR_FORMAT,
                            "run bytes: %zu bytes of rows for %llu instants of %d values", room,
                            (unsigned long long)h->n_out, (int)h->row_len);
    return VS_OK;
}

vs_status vs_run_decode(const unsigned char *bytes, size_t len, const vs_vehicle *v, vs_run **out,
                        vs_error *err)
{
    *out = NULL;
    header h;
    vs_status st = read_header(bytes, len, v, &h, err);
    if (st != VS_OK)
        return st;
    vs_run *r = vs_run_new(v, (size_t)h.n_out);
    if (!r)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for a run of %llu output instants",
                            (unsigned long long)h.n_out);
    if (r->row_len != h.row_len) {
        vs_run_free(r);
        return vs_error_set(err, VS_ERR_FORMAT, "run bytes: rows of %d values, here %d", (int)h.row_len,
                            r->row_len);
    }
    const unsigned char *p = bytes + sizeof h;
    memcpy(&r->options, p, sizeof r->options), p += sizeof r->options;
    memcpy(&r->equilibrium, p, sizeof r->equilibrium), p += sizeof r->equilibrium;
    memcpy(&r->vehicle, p, sizeof r->vehicle), p += sizeof r->vehicle;
    size_t rows = (size_t)h.n_out * (size_t)h.row_len * sizeof(double);
    if (rows)
        memcpy(r->rows, p, rows);
    r->n_out = (size_t)h.n_out;
    r->steps = (size_t)h.steps;
    r->diverged = h.diverged;
    r->t_stopped = h.t_stopped;
    memcpy(r->t_past_end, h.t_past_end, sizeof h.t_past_end);
    memcpy(r->t_airborne, h.t_airborne, sizeof h.t_airborne);
    memcpy(r->point_body, h.point_body, sizeof h.point_body);
    *out = r;
    return VS_OK;
}

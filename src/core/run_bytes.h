/* run_bytes.h — a run's recorded data as bytes and back (issue 16: the runs
 * of vs.simulate_many simulated on one MPI rank and sent to the others).
 *
 * The bytes hold what vs_simulate recorded: the rows (one per output
 * instant), the options, the equilibrium, the vehicle as simulated, the
 * step count and what happened on the road, bit for bit (doubles as their
 * 8 bytes). The channel names and layout are not sent: they follow from the
 * vehicle, which every rank of an SPMD job holds. The ranks of one job run
 * the same vehsim on machines of one kind (the same struct layouts and byte
 * order): the header records the sizes and a marker of the byte order, and
 * a buffer from another layout is refused, as is a truncated or altered one
 * (a checksum over the whole). */
#ifndef VS_RUN_BYTES_H
#define VS_RUN_BYTES_H

#include <stddef.h>

#include "error.h"
#include "run.h"

/* The size of run r's bytes. */
size_t vs_run_encoded_size(const vs_run *r);

/* Run r as bytes: *bytes (malloc'd, the caller frees it) of *len bytes.
 * VS_ERR_MEMORY leaves *bytes NULL. */
vs_status vs_run_encode(const vs_run *r, unsigned char **bytes, size_t *len, vs_error *err);

/* The run the bytes hold, of vehicle v (the job's vehicle: its channels),
 * in *out (the caller frees it with vs_run_free). A buffer that is not a
 * whole run of this vehicle is refused with VS_ERR_FORMAT (*out NULL). */
vs_status vs_run_decode(const unsigned char *bytes, size_t len, const vs_vehicle *v, vs_run **out,
                        vs_error *err);

#endif

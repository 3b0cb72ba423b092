/* vehsim.h — the whole public C API of libvehsim in one include:
 *
 *   #include <vehsim/vehsim.h>     cc ... $(pkg-config --cflags --libs vehsim)
 *
 * Conventions every function keeps: the vs_ prefix; a vs_status return with a
 * vs_error * as the LAST argument, filled with a message that names the
 * object, the field and the value; inputs first and results after them, just
 * before err (vs_simulate(v, route, opt, &run, &err)); only the functions
 * that initialise the object they are given take it first
 * (vs_charac_init(&ch, ...), vs_profile_alloc(&p, n, ...), vs_model_init).
 * Objects made with *_new/_load/_parse are freed with their *_free. No
 * function prints, exits or aborts. The headers below may also be included
 * one by one; those of the optimisers' internals (optim_eval.h, the
 * methods' entry points) are not installed. */
#ifndef VS_VEHSIM_H
#define VS_VEHSIM_H

/* errors, and the stop request long work polls */
#include "error.h"
#include "interrupt.h"

/* roads: point lists, generators, files, the spline a run queries */
#include "profile.h"
#include "road_gen.h"
#include "crg.h"
#include "route.h"

/* the vehicle and its physics */
#include "charac.h"
#include "vehicle.h"
#include "tyre.h"
#include "tyre_map.h"
#include "model.h"
#include "equilibrium.h"
#include "linear.h"

/* simulations, one or many at once, and what is measured on them */
#include "pool.h"
#include "run.h"
#include "batch.h"
#include "stats.h"
#include "comfort.h"
#include "spectrum.h"

/* optimisation (generic over C callbacks) */
#include "optim.h"

/* output files: atomic writes, gnuplot text, study checkpoints */
#include "outfile.h"
#include "gnuplot_text.h"
#include "checkpoint.h"

#endif

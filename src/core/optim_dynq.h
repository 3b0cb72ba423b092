/* optim_dynq.h — Dynamic-Q (Snyman & Hay 2002; docs/theory/optimisers.md "Dynamic-Q"):
 * successive spherical quadratic approximations of f, g_j and h_j, built
 * from one forward-difference sweep (n + 1 points in one batch) per
 * iterate, each approximate subproblem solved by LFOPC (optim_lfopc.c)
 * without further simulations. Called through
 * vs_optim_minimize("dynamic-q", ...) (optim.h); every choice is
 * documented at the top of optim_dynq.c. The history has one record per
 * iteration (phase 0, step = iteration; step 0 is x0). */
#ifndef VS_OPTIM_DYNQ_H
#define VS_OPTIM_DYNQ_H

#include "optim_eval.h"

/* The problem has been checked by vs_optim_minimize; res is initialised. */
vs_status vs_optim_dynq(const vs_optim_problem *p, const double *x0, const vs_optim_options *o,
                        vs_optim_result *res, vs_error *err);

#endif

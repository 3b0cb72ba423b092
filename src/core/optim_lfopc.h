/* optim_lfopc.h — Snyman's leap-frog method LFOP and its constrained,
 * three-phase form LFOPC (docs/theory/optimisers.md; thesis §2.2 and appendix A.5).
 * Called through vs_optim_minimize("lfopc", ...) (optim.h); the per-step
 * history (phase, step, x, F, ||grad F||, Δt) is what the vehicle layer
 * writes as the thesis's lfopc.out. Deviations from the literal algorithm
 * are documented at the top of optim_lfopc.c; options.literal = 1 turns
 * them off for comparison. */
#ifndef VS_OPTIM_LFOPC_H
#define VS_OPTIM_LFOPC_H

#include "optim_eval.h"

/* The problem has been checked by vs_optim_minimize; res is initialised. */
vs_status vs_optim_lfopc(const vs_optim_problem *p, const double *x0, const vs_optim_options *o,
                         vs_optim_result *res, vs_error *err);

#endif

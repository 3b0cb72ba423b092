/* optim_nlopt.h — NLopt's algorithms behind vehsim's problem struct
 * (optim.h), the peers LFOPC is compared with (docs/theory/optimisers.md "Peers: NLopt"):
 *   nlopt.slsqp   sequential quadratic programming (g, h, bounds)
 *   nlopt.ccsaq   conservative convex separable quadratic approximations
 *   nlopt.mma     method of moving asymptotes (both: g and bounds; h through
 *                 NLopt's augmented Lagrangian AUGLAG_EQ around them)
 *   nlopt.cobyla  derivative-free linear approximations (g, h, bounds)
 *   nlopt.bobyqa  derivative-free quadratic models, bounds only: a problem
 *                 with g or h is refused (use nlopt.cobyla or lfopc)
 * Gradient-based ones get vehsim's forward differences (one batch of n + 1
 * points, optim_eval.c) or the problem's analytic gradients; evaluations are
 * counted the same way as for LFOPC (every point, FD points included). */
#ifndef VS_OPTIM_NLOPT_H
#define VS_OPTIM_NLOPT_H

#include "optim_eval.h"

/* method: one of the "nlopt.*" names; the problem has been checked. */
vs_status vs_optim_nlopt(const char *method, const vs_optim_problem *p, const double *x0,
                         const vs_optim_options *o, vs_optim_result *res, vs_error *err);

#endif

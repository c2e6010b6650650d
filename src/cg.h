/* cg.h: preconditioned conjugate gradients on the GMRES operator interface (gmres.h).
 *
 * For a symmetric positive definite A and M^-1 (block Jacobi of K_eff): one operator product,
 * one preconditioner application, two reductions (batched dots) and three vector updates per
 * iteration, against GMRES(m)'s growing Gram-Schmidt sweeps, and no restart: CG keeps its
 * whole Krylov history through its short recurrence, where GMRES(30) stagnates on the
 * hundreds of iterations a stiff step asks for (docs/SOLVER.md, "Krylov method").
 *
 * The stopping test is GMRES's: ||b - A x|| <= max(rtol ||b||, atol), r the recursively
 * updated residual (the unpreconditioned one: no extra product). A direction with
 * p^T A p <= 0 (A not positive definite along p, or not symmetric enough for CG's
 * recurrence) ends the solve with GMRES_DIVERGED_BREAKDOWN and x as far as it got, for
 * the caller to solve again with GMRES. opt->restart and opt->trust_estimate are unused. */
#ifndef PARASOL_CG_H
#define PARASOL_CG_H

#include "gmres.h"

/* reals of scratch cg_solve needs for n local entries (4 vectors) */
size_t cg_work_size(lidx n);
/* Solve A x = b, x the initial guess on entry (opt->x0_zero: the caller promises x = 0).
 * res->iterations counts operator products after the first residual. */
int cg_solve(const gmres_op *op, const real *b, real *x, const gmres_opts *opt, real *work,
             gmres_result *res);

#endif

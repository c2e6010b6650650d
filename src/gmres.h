/* gmres.h: restarted, right-preconditioned GMRES(m) (classical Gram-Schmidt, selective
 * reorthogonalization) on an
 * abstract distributed operator: vectors of n local entries per rank, every inner product
 * through op->dots (system mode, or element mode with the dots over the owned part:
 * operator.c's one-exchange operators). */
#ifndef PARASOL_GMRES_H
#define PARASOL_GMRES_H

#include "types.h"

typedef struct {
  lidx n;                                                      /* local length */
  void (*apply)(void *ctx, const real *x, real *y);            /* y = A x */
  void (*precond)(void *ctx, const real *x, real *y);          /* y = M^-1 x (NULL: identity) */
  /* global dot products: out[k] = sum over ranks of <x[k], y[k]>, k < nd (one Allreduce);
   * nd goes up to restart + 1 (the batched Gram-Schmidt projections) */
  void (*dots)(void *ctx, int nd, const real *const *x, const real *const *y, real *out);
  void *ctx;
} gmres_op;

/* Reasons, not errors (PETSc's lesson). */
enum { GMRES_CONVERGED = 0, GMRES_DIVERGED_ITS = 1, GMRES_DIVERGED_BREAKDOWN = 2,
       GMRES_DIVERGED_NANORINF = 3 };

typedef struct {
  real rtol;      /* stop when ||b - A x|| <= rtol ||b|| (true, unpreconditioned residual) */
  real atol;      /* or when ||b - A x|| <= atol */
  int restart;    /* m */
  int max_it;     /* total iterations */
  int x0_zero;    /* 1: the caller promises x = 0 on entry, so r0 = b without a product
                   * (Newton's corrections start from zero: one product of ~15 per solve) */
  int trust_estimate;  /* 1: a cycle whose Givens estimate met the tolerance is converged
                        * without recomputing b - A x (PETSc's test; rnorm is then the
                        * estimate). Restarts and breakdowns still use the true residual. */
} gmres_opts;

typedef struct {
  int reason;     /* GMRES_* */
  int iterations;
  real rnorm0;    /* ||b - A x0|| */
  real rnorm;     /* final true residual norm */
} gmres_result;

/* Solve A x = b, x holds the initial guess on entry. work is scratch owned by the caller
 * (gmres_work_size(n, m) reals) so a time loop allocates it once. */
size_t gmres_work_size(lidx n, int restart);
int gmres_solve(const gmres_op *op, const real *b, real *x, const gmres_opts *opt,
                real *work, gmres_result *res);
const char *gmres_reason_name(int reason);
/* The start every Krylov solve shares (GMRES here, CG in cg.c): res from ||b|| and the first
 * residual's norm; returns 1 when these decide the solve (not finite: NANORINF; b = 0: x = 0,
 * converged), 0 when it is to iterate (res->reason DIVERGED_ITS until it converges). */
int krylov_start(lidx n, real bnorm, real rnorm0, int finite, real *x, gmres_result *res);

#endif

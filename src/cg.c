/* cg.c: preconditioned conjugate gradients (Hestenes-Stiefel), reductions batched.
 *
 *   r = b - A x, z = M^-1 r, p = z, rho = <r, z>
 *   repeat: q = A p; alpha = rho / <p, q>; x += alpha p; r -= alpha q; z = M^-1 r;
 *           (rho', <r, r>) in one reduction; stop on ||r||; p = z + (rho'/rho) p
 *
 * Two reductions per iteration: <p, q> must be known before r is updated, and <r, z> with
 * ||r||^2 after (pipelined variants that merge them change the rounding and need an extra
 * product's worth of vector work; with 2-128 ranks the latency does not pay for it).
 * Every dot goes through op->dots, so the sums and bits are those of the rank-independent
 * blocked dots (vec.h) and the same for any thread count. */
#include "cg.h"

#include <math.h>
#include "error.h"
#include "vec.h"

size_t cg_work_size(lidx n) { return 4 * (size_t)(n > 0 ? n : 0); }

static void dots(const gmres_op *op, int nd, const real *x0, const real *y0, const real *x1,
                 const real *y1, const real *x2, const real *y2, real *out)
{
  const real *x[3] = {x0, x1, x2}, *y[3] = {y0, y1, y2};
  op->dots(op->ctx, nd, x, y, out);
}

static void precond(const gmres_op *op, const real *r, real *z)
{
  if (op->precond) op->precond(op->ctx, r, z);
  else vec_copy(op->n, r, z);
}

int cg_solve(const gmres_op *op, const real *b, real *x, const gmres_opts *opt, real *work,
             gmres_result *res)
{
  CHECK(op && op->apply && op->dots && b && x && opt && work && res, PS_EINTERNAL, "cg_solve: NULL argument");
  CHECK(opt->max_it >= 0, PS_EINPUT, "CG iteration limit must be >= 0 (got %d)", opt->max_it);
  CHECK(op->n >= 0, PS_EINTERNAL, "cg_solve: negative local length %d", (int)op->n);
  const lidx n = op->n;
  real *r = work, *z = r + n, *p = z + n, *q = p + n;

  if (opt->x0_zero) vec_copy(n, b, r);
  else {
    op->apply(op->ctx, x, q);
    vec_waxpy(n, -1.0, q, b, r);
  }
  precond(op, r, z);
  real o[3];
  dots(op, 3, r, z, r, r, b, b, o);
  real rho = o[0], rr = o[1];
  const real bnorm = sqrt(o[2]);
  if (krylov_start(n, bnorm, sqrt(rr), isfinite(rho), x, res)) return PS_OK;
  const real tol = fmax(opt->rtol * bnorm, opt->atol);
  vec_copy(n, z, p);
  int it = 0;
  for (;;) {
    if (sqrt(rr) <= tol) { res->reason = GMRES_CONVERGED; break; }
    if (it >= opt->max_it) { res->reason = GMRES_DIVERGED_ITS; break; }
    op->apply(op->ctx, p, q);
    real pq;
    dots(op, 1, p, q, NULL, NULL, NULL, NULL, &pq);
    if (!isfinite(pq)) { res->reason = GMRES_DIVERGED_NANORINF; break; }
    /* p^T A p <= 0 (or rho <= 0: M^-1 not positive definite): CG's minimization has no
     * meaning along p; x stays as far as it got */
    if (!(pq > 0) || !(rho > 0)) { res->reason = GMRES_DIVERGED_BREAKDOWN; break; }
    const real alpha = rho / pq;
    vec_axpy(n, alpha, p, x);
    vec_axpy(n, -alpha, q, r);
    it++;
    precond(op, r, z);
    dots(op, 2, r, z, r, r, NULL, NULL, o);
    if (!isfinite(o[0]) || !isfinite(o[1])) { res->reason = GMRES_DIVERGED_NANORINF; rr = o[1]; break; }
    const real beta = o[0] / rho;
    rho = o[0];
    rr = o[1];
    vec_aypx(n, beta, z, p);
  }
  res->iterations = it;
  res->rnorm = sqrt(rr);
  return PS_OK;
}

/* t310_cg: preconditioned conjugate gradients (cg.h) on small serial operators:
 *  (a) an SPD tridiagonal system with a known solution: CG with Jacobi reaches rtol 1e-12
 *      within n iterations, recovers x to 1e-10, and its reported (recursive) residual is the
 *      true ||b - A x||;
 *  (b) a diagonal with three distinct values spans a Krylov space of dimension 3: exactly 3
 *      iterations, converged, exact;
 *  (c) a spectrum spread evenly over [1, kappa] converges no slower than CG's bound
 *      2 ((sqrt(kappa) - 1) / (sqrt(kappa) + 1))^k on the error's A-norm allows for the
 *      residual (times sqrt(kappa)), and not below half of it (the bound is nearly attained
 *      there, so a broken recurrence shows);
 *  (d) indefinite operators break down at the direction with p^T A p <= 0 and leave x
 *      where it got (0 here);
 *  (e) the iteration cap, a zero right-hand side, an exact initial guess and a NaN. */
#include "lib/gmres_util.h"
#include "cg.h"

static gmres_result cg(test_mat *M, int jacobi, const real *b, real *x, real rtol, int max_it, int x0_zero)
{
  gmres_op op = test_op(M, jacobi);
  gmres_opts o = { rtol, 0.0, 30, max_it, x0_zero, 0 };
  gmres_result r;
  real *work = malloc(sizeof *work * (cg_work_size(M->n) + 1));
  int e = cg_solve(&op, b, x, &o, work, &r);
  free(work);
  if (e) FAIL("cg_solve returned %d: %s", e, ps_errmsg());
  return r;
}

int main(void)
{
  enum { N = 40 };
  real lo[N], di[N], up[N], xe[N], b[N], x[N];

  /* (a) */
  for (int i = 0; i < N; i++) { lo[i] = -1.0; di[i] = 2.5 + 0.05 * i; up[i] = -1.0; xe[i] = sin(0.3 * i) + 0.1 * i; }
  test_mat M = { N, NULL, lo, di, up, 0 };
  test_apply(&M, xe, b);
  for (int i = 0; i < N; i++) x[i] = 0;
  gmres_result r = cg(&M, 1, b, x, 1e-12, N, 1);
  if (r.reason != GMRES_CONVERGED) FAIL("(a): %s after %d", gmres_reason_name(r.reason), r.iterations);
  const real bn = sqrt(vec_dot_blocked(N, b, b));
  const real tr = test_true_residual(&M, b, x);
  if (tr > 2e-12 * bn) FAIL("(a): true residual %g above the tolerance %g", tr, 1e-12 * bn);
  if (fabs(tr - r.rnorm) > 1e-3 * tr + 1e-14 * bn) FAIL("(a): reported residual %g, true %g", r.rnorm, tr);
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - xe[i]) > 1e-10) FAIL("(a): x[%d] = %.17g, want %.17g", i, x[i], xe[i]);

  /* (b) */
  real z[N] = { 0 }, d[N];
  for (int i = 0; i < N; i++) { d[i] = 1.0 + i % 3; b[i] = 1.0 + i; x[i] = 0; }
  test_mat D = { N, NULL, z, d, z, 0 };
  r = cg(&D, 0, b, x, 1e-13, 100, 1);
  if (r.reason != GMRES_CONVERGED || r.iterations != 3)
    FAIL("(b): %s after %d iterations, want converged after 3", gmres_reason_name(r.reason), r.iterations);
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - b[i] / d[i]) > 1e-12 * b[i]) FAIL("(b): x[%d] = %.17g", i, x[i]);

  /* (c) a diagonal with K = 2000 eigenvalues evenly spread over [1, kappa], kappa = 100 (the
   * spectrum for which Chebyshev's bound is nearly attained) */
  enum { K = 2000 };
  real *dk = malloc(sizeof *dk * 4 * K), *zk = dk + K, *bk = zk + K, *xk = bk + K;
  const real kappa = 100, rtol = 1e-8, rho = (sqrt(kappa) - 1) / (sqrt(kappa) + 1);
  for (int i = 0; i < K; i++) { dk[i] = 1 + (kappa - 1) * i / (K - 1.0); zk[i] = 0; bk[i] = 1; xk[i] = 0; }
  test_mat P = { K, NULL, zk, dk, zk, 0 };
  /* ||r_k|| / ||r_0|| <= sqrt(kappa) ||e_k||_A / ||e_0||_A <= 2 sqrt(kappa) rho^k */
  const int bound = (int)ceil(log(rtol / (2 * sqrt(kappa))) / log(rho));
  r = cg(&P, 0, bk, xk, rtol, 10 * K, 1);
  if (r.reason != GMRES_CONVERGED) FAIL("(c): %s after %d", gmres_reason_name(r.reason), r.iterations);
  if (r.iterations > bound) FAIL("(c): %d iterations, CG's bound allows %d (kappa %.0f)", r.iterations, bound, kappa);
  if (r.iterations < bound / 2) FAIL("(c): %d iterations, fewer than half the bound's %d: the test has lost its bite", r.iterations, bound);

  /* (d) diag(1, -1), b = (1, 1): p^T A p = 0 at the first direction; diag(1, -2): < 0 */
  real d2[2] = { 1, -1 }, z2[2] = { 0, 0 }, b2[2] = { 1, 1 }, x2[2] = { 0, 0 };
  test_mat I1 = { 2, NULL, z2, d2, z2, 0 };
  r = cg(&I1, 0, b2, x2, 1e-10, 10, 1);
  if (r.reason != GMRES_DIVERGED_BREAKDOWN || r.iterations != 0 || x2[0] != 0 || x2[1] != 0)
    FAIL("(d) diag(1, -1): %s after %d, x = (%g, %g); want a breakdown at 0 with x = 0",
         gmres_reason_name(r.reason), r.iterations, x2[0], x2[1]);
  d2[1] = -2;
  r = cg(&I1, 0, b2, x2, 1e-10, 10, 1);
  if (r.reason != GMRES_DIVERGED_BREAKDOWN || r.iterations != 0)
    FAIL("(d) diag(1, -2): %s after %d, want a breakdown at 0", gmres_reason_name(r.reason), r.iterations);
  if (fabs(r.rnorm - sqrt(2.0)) > 1e-15) FAIL("(d): residual %.17g, want sqrt(2)", r.rnorm);

  /* (e) the cap: (c)'s system with 5 iterations; zero b; an exact guess; a NaN in b */
  for (int i = 0; i < K; i++) xk[i] = 0;
  r = cg(&P, 0, bk, xk, 1e-12, 5, 1);
  if (r.reason != GMRES_DIVERGED_ITS || r.iterations != 5)
    FAIL("(e) cap: %s after %d, want the limit after 5", gmres_reason_name(r.reason), r.iterations);
  if (fabs(test_true_residual(&P, bk, xk) - r.rnorm) > 1e-10 * r.rnorm) FAIL("(e) cap: reported residual is not the true one");
  free(dk);
  for (int i = 0; i < N; i++) { b[i] = 0; x[i] = 7; }
  r = cg(&M, 1, b, x, 1e-10, 10, 0);
  if (r.reason != GMRES_CONVERGED || x[0] != 0 || x[N - 1] != 0) FAIL("(e) b = 0: %s, x[0] = %g", gmres_reason_name(r.reason), x[0]);
  test_apply(&M, xe, b);
  for (int i = 0; i < N; i++) x[i] = xe[i];
  M.napply = 0;
  r = cg(&M, 1, b, x, 1e-10, 10, 0);
  if (r.reason != GMRES_CONVERGED || r.iterations != 0 || M.napply != 1)
    FAIL("(e) exact guess: %s after %d iterations and %d products, want converged after 0 and 1",
         gmres_reason_name(r.reason), r.iterations, M.napply);
  b[3] = NAN;
  for (int i = 0; i < N; i++) x[i] = 0;
  r = cg(&M, 1, b, x, 1e-10, 10, 1);
  if (r.reason != GMRES_DIVERGED_NANORINF) FAIL("(e) NaN: %s, want NaN or Inf", gmres_reason_name(r.reason));
  return 0;
}

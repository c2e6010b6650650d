/* t301_gmres_tridiag: a nonsymmetric tridiagonal system (convection-diffusion like) with a
 * known solution: full GMRES reaches rtol 1e-12 within n iterations and recovers x to 1e-10;
 * GMRES(5) restarted also converges and its reported residual is the true one. */
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 40 };
  real lo[N], di[N], up[N], xe[N], b[N], x[N];
  for (int i = 0; i < N; i++) { lo[i] = -1.5; di[i] = 4.0; up[i] = -0.5; xe[i] = sin(0.3 * i) + 0.1 * i; }
  test_mat M = { N, NULL, lo, di, up, 0 };
  test_apply(&M, xe, b);

  for (int i = 0; i < N; i++) x[i] = 0;
  gmres_result r = test_solve(&M, 0, b, x, 1e-12, 0, N, N);
  if (r.reason != GMRES_CONVERGED) FAIL("full GMRES: %s after %d", gmres_reason_name(r.reason), r.iterations);
  real bn = sqrt(vec_dot_blocked(N, b, b));
  if (test_true_residual(&M, b, x) > 1e-12 * bn) FAIL("true residual %g above tolerance", test_true_residual(&M, b, x));
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - xe[i]) > 1e-10) FAIL("x[%d] = %.17g, want %.17g", i, x[i], xe[i]);

  for (int i = 0; i < N; i++) x[i] = 0;
  r = test_solve(&M, 1, b, x, 1e-10, 0, 5, 500);
  if (r.reason != GMRES_CONVERGED) FAIL("GMRES(5)+Jacobi: %s after %d", gmres_reason_name(r.reason), r.iterations);
  real tr = test_true_residual(&M, b, x);
  if (tr > 1e-10 * bn || fabs(tr - r.rnorm) > 1e-6 * tr + 1e-300)
    FAIL("GMRES(5): reported %g, true %g, tolerance %g", r.rnorm, tr, 1e-10 * bn);
  return 0;
}

/* t300_gmres_diagonal: GMRES on diag(1..10) is exact within n iterations; with Jacobi
 * (M^-1 = A^-1) it is exact in one iteration; a nonzero initial guess is used. */
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 10 };
  real d[N], z[N] = { 0 }, b[N], x[N];
  for (int i = 0; i < N; i++) { d[i] = i + 1; b[i] = 1.0 + 0.5 * i; }
  test_mat M = { N, NULL, z, d, z, 0 };

  for (int i = 0; i < N; i++) x[i] = 0.3;
  gmres_result r = test_solve(&M, 0, b, x, 1e-13, 0, 30, 100);
  if (r.reason != GMRES_CONVERGED) FAIL("unpreconditioned: %s", gmres_reason_name(r.reason));
  if (r.iterations > N) FAIL("unpreconditioned: %d iterations > n = %d", r.iterations, N);
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - b[i] / d[i]) > 1e-12) FAIL("x[%d] = %.17g, want %.17g", i, x[i], b[i] / d[i]);
  if (fabs(r.rnorm - test_true_residual(&M, b, x)) > 1e-14 * r.rnorm0)
    FAIL("reported residual %g is not the true one %g", r.rnorm, test_true_residual(&M, b, x));

  for (int i = 0; i < N; i++) x[i] = 0;
  r = test_solve(&M, 1, b, x, 1e-13, 0, 30, 100);
  if (r.reason != GMRES_CONVERGED || r.iterations != 1)
    FAIL("Jacobi: %s after %d iterations, want converged after 1", gmres_reason_name(r.reason),
         r.iterations);
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - b[i] / d[i]) > 1e-14 * fabs(b[i] / d[i]))
      FAIL("Jacobi: x[%d] = %.17g, want %.17g", i, x[i], b[i] / d[i]);
  return 0;
}

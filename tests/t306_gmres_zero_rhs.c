/* t306_gmres_zero_rhs: b = 0 gives x = 0 (whatever the guess), converged at 0 iterations;
 * an exact initial guess converges at 0 iterations without touching x; max_it = 0 with a
 * nonzero residual is DIVERGED_ITS at 0 iterations; restart 0 is a PS_EINPUT error. */
#include <string.h>
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 5 };
  real lo[N], di[N], up[N], b[N], x[N];
  for (int i = 0; i < N; i++) { lo[i] = -1; di[i] = 3; up[i] = -1; b[i] = 0; x[i] = 7.0 - i; }
  test_mat M = { N, NULL, lo, di, up, 0 };
  gmres_result r = test_solve(&M, 1, b, x, 1e-8, 0, 3, 10);
  if (r.reason != GMRES_CONVERGED || r.iterations != 0) FAIL("b = 0: %s after %d", gmres_reason_name(r.reason), r.iterations);
  for (int i = 0; i < N; i++) if (x[i] != 0) FAIL("b = 0: x[%d] = %g", i, x[i]);
  if (r.rnorm != 0 || !(r.rnorm0 > 0)) FAIL("b = 0: rnorm %g rnorm0 %g", r.rnorm, r.rnorm0);

  real xe[N];
  for (int i = 0; i < N; i++) xe[i] = x[i] = 1.0 + i;
  test_apply(&M, xe, b);
  M.napply = 0;
  r = test_solve(&M, 0, b, x, 1e-8, 0, 3, 10);
  if (r.reason != GMRES_CONVERGED || r.iterations != 0) FAIL("exact guess: %s after %d", gmres_reason_name(r.reason), r.iterations);
  for (int i = 0; i < N; i++) if (x[i] != xe[i]) FAIL("exact guess changed x[%d]", i);
  if (M.napply != 1) FAIL("exact guess: %d operator applications, want 1", M.napply);

  for (int i = 0; i < N; i++) x[i] = 0;
  r = test_solve(&M, 0, b, x, 1e-8, 0, 3, 0);
  if (r.reason != GMRES_DIVERGED_ITS || r.iterations != 0) FAIL("max_it 0: %s after %d", gmres_reason_name(r.reason), r.iterations);

  gmres_op op = test_op(&M, 0);
  gmres_opts o = { 1e-8, 0, 0, 10, 0, 0 };
  real work[64];
  if (gmres_solve(&op, b, x, &o, work, &r) != PS_EINPUT) FAIL("restart 0 accepted");
  if (!strstr(ps_errmsg(), "restart")) FAIL("restart 0: message '%s' does not name the restart", ps_errmsg());
  return 0;
}

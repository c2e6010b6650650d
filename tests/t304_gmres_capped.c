/* t304_gmres_capped: GMRES(5) capped at 20 iterations on a 1-D Laplacian that needs many
 * more says DIVERGED_ITS honestly: exactly 20 iterations, reported residual = true residual
 * of the returned x, above the tolerance, below the initial one (GMRES never increases it). */
#include <string.h>
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 200 };
  real lo[N], di[N], up[N], b[N], x[N];
  for (int i = 0; i < N; i++) { lo[i] = -1; di[i] = 2; up[i] = -1; b[i] = 1; x[i] = 0; }
  test_mat M = { N, NULL, lo, di, up, 0 };
  gmres_result r = test_solve(&M, 1, b, x, 1e-10, 0, 5, 20);
  if (r.reason != GMRES_DIVERGED_ITS) FAIL("reason %s, want DIVERGED_ITS", gmres_reason_name(r.reason));
  if (r.iterations != 20) FAIL("%d iterations, want 20", r.iterations);
  real tr = test_true_residual(&M, b, x), bn = sqrt((real)N);
  if (fabs(tr - r.rnorm) > 1e-10 * tr) FAIL("reported residual %.17g, true %.17g", r.rnorm, tr);
  if (!(r.rnorm > 1e-10 * bn)) FAIL("residual %g is below the tolerance: not a capped case", r.rnorm);
  if (!(r.rnorm < r.rnorm0)) FAIL("residual %g did not drop below the initial %g", r.rnorm, r.rnorm0);
  if (r.rnorm0 != bn) FAIL("rnorm0 %.17g, want ||b|| = %.17g", r.rnorm0, bn);
  if (strcmp(gmres_reason_name(r.reason), "converged") == 0) FAIL("reason name says converged");
  return 0;
}

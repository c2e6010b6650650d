/* t302_gmres_3x3: a dense nonsymmetric 3x3 with solution (1, -2, 3): exact in at most 3
 * iterations; GMRES(1) (positive-definite symmetric part) also converges, more slowly. */
#include "lib/gmres_util.h"

int main(void)
{
  const real A[9] = { 4, -1, 2,
                      1, 5, -2,
                      3, 0, 6 };
  const real xe[3] = { 1, -2, 3 };
  real b[3], x[3] = { 0, 0, 0 };
  test_mat M = { 3, A, NULL, NULL, NULL, 0 };
  test_apply(&M, xe, b);   /* b = (12, -15, 21) */
  if (b[0] != 12 || b[1] != -15 || b[2] != 21) FAIL("test matrix product wrong");

  gmres_result r = test_solve(&M, 0, b, x, 1e-14, 0, 3, 3);
  if (r.reason != GMRES_CONVERGED || r.iterations > 3)
    FAIL("GMRES(3): %s after %d", gmres_reason_name(r.reason), r.iterations);
  for (int i = 0; i < 3; i++)
    if (fabs(x[i] - xe[i]) > 1e-13) FAIL("x[%d] = %.17g, want %g", i, x[i], xe[i]);

  x[0] = x[1] = x[2] = 0;
  r = test_solve(&M, 0, b, x, 1e-10, 0, 1, 500);
  if (r.reason != GMRES_CONVERGED) FAIL("GMRES(1): %s after %d", gmres_reason_name(r.reason), r.iterations);
  if (r.iterations <= 3) FAIL("GMRES(1) took %d iterations: restart did not act", r.iterations);
  for (int i = 0; i < 3; i++)
    if (fabs(x[i] - xe[i]) > 1e-8) FAIL("GMRES(1): x[%d] = %.17g, want %g", i, x[i], xe[i]);
  return 0;
}

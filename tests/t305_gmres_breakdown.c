/* t305_gmres_breakdown: (a) happy breakdown: a diagonal with two distinct values spans an
 * invariant Krylov space of dimension 2, so GMRES stops after exactly 2 iterations,
 * converged and exact; (b) the nilpotent shift A e_i = e_{i+1} with b = e_0 (b outside the
 * range of A) breaks down with a singular Hessenberg: DIVERGED_BREAKDOWN after n iterations,
 * x stays 0, residual 1; (c) A = 0 breaks down at the first iteration. */
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 10 };
  real z[N] = { 0 }, d[N], b[N], x[N];

  for (int i = 0; i < N; i++) { d[i] = i % 2 ? 3.0 : 1.0; b[i] = 1.0 + i; x[i] = 0; }
  test_mat D = { N, NULL, z, d, z, 0 };
  gmres_result r = test_solve(&D, 0, b, x, 1e-14, 0, 30, 100);
  if (r.reason != GMRES_CONVERGED || r.iterations != 2)
    FAIL("happy breakdown: %s after %d iterations, want converged after 2", gmres_reason_name(r.reason), r.iterations);
  for (int i = 0; i < N; i++)
    if (fabs(x[i] - b[i] / d[i]) > 1e-13 * fabs(b[i])) FAIL("happy: x[%d] = %.17g", i, x[i]);

  real sub[N];
  for (int i = 0; i < N; i++) { sub[i] = i > 0 ? 1.0 : 0.0; b[i] = i == 0; x[i] = 0; }
  test_mat S = { N, NULL, sub, z, z, 0 };
  r = test_solve(&S, 0, b, x, 1e-10, 0, 30, 100);
  if (r.reason != GMRES_DIVERGED_BREAKDOWN)
    FAIL("shift: %s after %d, want breakdown", gmres_reason_name(r.reason), r.iterations);
  if (r.iterations != N) FAIL("shift: breakdown after %d iterations, want %d", r.iterations, N);
  if (fabs(r.rnorm - 1) > 1e-14) FAIL("shift: residual %.17g, want 1", r.rnorm);
  for (int i = 0; i < N; i++) if (x[i] != 0) FAIL("shift: x[%d] = %g, want 0", i, x[i]);

  for (int i = 0; i < N; i++) { b[i] = 1; x[i] = 0; }
  test_mat Z = { N, NULL, z, z, z, 0 };
  r = test_solve(&Z, 0, b, x, 1e-10, 0, 30, 100);
  if (r.reason != GMRES_DIVERGED_BREAKDOWN || r.iterations != 1)
    FAIL("A = 0: %s after %d, want breakdown after 1", gmres_reason_name(r.reason), r.iterations);
  return 0;
}

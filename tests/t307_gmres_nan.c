/* t307_gmres_nan: an operator that produces a NaN after a few products, and a right-hand
 * side with an Inf, both end with DIVERGED_NANORINF (a reason, not a crash or a hang);
 * x keeps the last finite iterate. */
#include "lib/gmres_util.h"

static int nan_after;
static void apply_nan(void *ctx, const real *x, real *y)
{
  test_mat *M = ctx;
  test_apply(ctx, x, y);
  if (M->napply > nan_after) y[1] = NAN;
}

int main(void)
{
  enum { N = 8 };
  real lo[N], di[N], up[N], b[N], x[N];
  for (int i = 0; i < N; i++) { lo[i] = -1; di[i] = 2.5; up[i] = -1.2; b[i] = 1; x[i] = 0; }
  test_mat M = { N, NULL, lo, di, up, 0 };
  gmres_op op = test_op(&M, 0);
  op.apply = apply_nan;
  gmres_opts o = { 1e-12, 0, 30, 100, 0, 0 };
  gmres_result r;
  real *work = malloc(sizeof *work * gmres_work_size(N, 30));
  nan_after = 3;
  if (gmres_solve(&op, b, x, &o, work, &r)) FAIL("status: %s", ps_errmsg());
  if (r.reason != GMRES_DIVERGED_NANORINF) FAIL("NaN operator: %s", gmres_reason_name(r.reason));
  for (int i = 0; i < N; i++) if (!isfinite(x[i])) FAIL("x[%d] not finite", i);

  M.napply = 0;
  nan_after = 1000;
  b[3] = INFINITY;
  if (gmres_solve(&op, b, x, &o, work, &r)) FAIL("status: %s", ps_errmsg());
  if (r.reason != GMRES_DIVERGED_NANORINF || r.iterations != 0) FAIL("Inf rhs: %s after %d", gmres_reason_name(r.reason), r.iterations);
  free(work);
  return 0;
}

/* t303_gmres_laplace: 1-D Laplacian tridiag(-1, 2, -1), rows scaled by factors from 1 to 10
 * (so Jacobi has something to undo). GMRES(30) with and without Jacobi reaches
 * rtol 1e-8 in the TRUE residual; Jacobi needs fewer iterations; full GMRES with Jacobi
 * takes at most n iterations. With x0_zero and trust_estimate (Newton's options) the same
 * solve takes the same iterations and exactly two products fewer (r0 = b, no final true
 * residual), and its true residual is within 10 % of the tolerance it reports meeting. */
#include "lib/gmres_util.h"

int main(void)
{
  enum { N = 64 };
  real lo[N], di[N], up[N], b[N], x[N];
  for (int i = 0; i < N; i++) {
    real s = pow(10.0, (real)((i * 37) % N) / (N - 1));   /* scrambled row scales */
    lo[i] = -s; di[i] = 2 * s; up[i] = -s;
    b[i] = s * (1.0 + 0.01 * i);
  }
  test_mat M = { N, NULL, lo, di, up, 0 };
  real bn = sqrt(vec_dot_blocked(N, b, b));
  int its[2];
  for (int jac = 0; jac <= 1; jac++) {
    for (int i = 0; i < N; i++) x[i] = 0;
    gmres_result r = test_solve(&M, jac, b, x, 1e-8, 0, 30, 20000);
    if (r.reason != GMRES_CONVERGED)
      FAIL("%s: %s after %d iterations", jac ? "Jacobi" : "none", gmres_reason_name(r.reason), r.iterations);
    real tr = test_true_residual(&M, b, x);
    if (tr > 1e-8 * bn) FAIL("%s: true residual %g > %g", jac ? "Jacobi" : "none", tr, 1e-8 * bn);
    if (fabs(tr - r.rnorm) > 1e-6 * tr) FAIL("reported residual %g, true %g", r.rnorm, tr);
    its[jac] = r.iterations;
    if (getenv("VERBOSE")) printf("jacobi %d: %d iterations\n", jac, r.iterations);
  }
  if (its[1] >= its[0]) FAIL("Jacobi took %d iterations, none %d: no gain", its[1], its[0]);

  for (int i = 0; i < N; i++) x[i] = 0;
  M.napply = 0;
  gmres_result full = test_solve(&M, 1, b, x, 1e-6, 0, 30, 20000);
  int nfull = M.napply;
  for (int i = 0; i < N; i++) x[i] = 0;
  M.napply = 0;
  {
    gmres_op op = test_op(&M, 1);
    gmres_opts o = { 1e-6, 0, 30, 20000, 1, 1 };
    gmres_result rt;
    real *work = malloc(sizeof *work * gmres_work_size(N, 30));
    if (gmres_solve(&op, b, x, &o, work, &rt)) FAIL("gmres_solve: %s", ps_errmsg());
    free(work);
    if (rt.reason != GMRES_CONVERGED || rt.iterations != full.iterations)
      FAIL("trusted estimate: %s after %d iterations, the checked solve %d", gmres_reason_name(rt.reason),
           rt.iterations, full.iterations);
    if (M.napply != nfull - 2) FAIL("trusted estimate: %d products, the checked solve %d", M.napply, nfull);
    real tr = test_true_residual(&M, b, x);
    if (!(rt.rnorm <= 1e-6 * bn) || tr > 1.1e-6 * bn) FAIL("trusted estimate %g, true residual %g, tol %g", rt.rnorm, tr, 1e-6 * bn);
  }
  for (int i = 0; i < N; i++) x[i] = 0;
  gmres_result r = test_solve(&M, 1, b, x, 1e-8, 0, N, N);
  if (r.reason != GMRES_CONVERGED) FAIL("full GMRES+Jacobi: %s after %d", gmres_reason_name(r.reason), r.iterations);
  return 0;
}

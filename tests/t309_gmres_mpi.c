/* NP: 1 2 */
/* t309_gmres_mpi: GMRES on a nonsymmetric tridiagonal system split by rows over the ranks
 * (dots made global with one MPI_Allreduce per call, the product through an Allgatherv)
 * agrees with the serial solve of the whole system on every rank: same reason, iteration
 * count within 1, solution within 1e-9 relative; all ranks report the same result. */
#include <mpi.h>
#include "lib/gmres_util.h"

enum { NG = 300 };
typedef struct { lidx n0, n; int *cnt, *dsp; real *full; } dist;

static void coef(lidx i, real *l, real *d, real *u) { *l = -1.3; *d = 2.6 + 0.4 * sin(i); *u = -0.9; }

static void dist_apply(void *ctx, const real *x, real *y)
{
  dist *D = ctx;
  MPI_Allgatherv(x, D->n, MPI_DOUBLE, D->full, D->cnt, D->dsp, MPI_DOUBLE, MPI_COMM_WORLD);
  for (lidx k = 0; k < D->n; k++) {
    lidx i = D->n0 + k;
    real l, d, u;
    coef(i, &l, &d, &u);
    y[k] = d * D->full[i] + (i > 0 ? l * D->full[i - 1] : 0) + (i + 1 < NG ? u * D->full[i + 1] : 0);
  }
}

static void dist_jacobi(void *ctx, const real *x, real *y)
{
  dist *D = ctx;
  for (lidx k = 0; k < D->n; k++) { real l, d, u; coef(D->n0 + k, &l, &d, &u); y[k] = x[k] / d; }
}

static void dist_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out)
{
  dist *D = ctx;
  real loc[64];                 /* GMRES asks up to restart + 1 = 21 dots at once */
  if (nd > 64) FAIL("%d dots in one call", nd);
  vec_dots_blocked(D->n, nd, x, y, loc);
  MPI_Allreduce(loc, out, nd, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);

  static real lo[NG], di[NG], up[NG], b[NG], xs[NG], full[NG];
  for (lidx i = 0; i < NG; i++) { coef(i, &lo[i], &di[i], &up[i]); b[i] = cos(0.05 * i) + 0.2; xs[i] = 0; }
  test_mat M = { NG, NULL, lo, di, up, 0 };
  gmres_result rs = test_solve(&M, 1, b, xs, 1e-11, 0, 20, 2000);
  if (rs.reason != GMRES_CONVERGED) FAIL("serial: %s", gmres_reason_name(rs.reason));

  int cnt[64], dsp[64];
  if (size > 64) FAIL("too many ranks");
  for (int r = 0; r < size; r++) { cnt[r] = NG / size + (r < NG % size); dsp[r] = r ? dsp[r - 1] + cnt[r - 1] : 0; }
  dist D = { dsp[rank], cnt[rank], cnt, dsp, full };
  gmres_op op = { D.n, dist_apply, dist_jacobi, dist_dots, &D };
  gmres_opts o = { 1e-11, 0, 20, 2000, 0, 0 };
  gmres_result rp;
  real *x = calloc((size_t)D.n + 1, sizeof *x), *work = malloc(sizeof *work * gmres_work_size(D.n, 20));
  if (gmres_solve(&op, b + D.n0, x, &o, work, &rp)) FAIL("status: %s", ps_errmsg());
  if (rp.reason != GMRES_CONVERGED) FAIL("rank %d: %s", rank, gmres_reason_name(rp.reason));
  if (abs(rp.iterations - rs.iterations) > 1) FAIL("rank %d: %d iterations, serial %d", rank, rp.iterations, rs.iterations);
  real xn = sqrt(vec_dot_blocked(NG, xs, xs));
  for (lidx k = 0; k < D.n; k++)
    if (fabs(x[k] - xs[D.n0 + k]) > 1e-9 * xn) FAIL("rank %d: x[%d] = %.17g, serial %.17g", rank, (int)(D.n0 + k), x[k], xs[D.n0 + k]);
  int its[2] = { rp.iterations, -rp.iterations }, ext[2];
  MPI_Allreduce(its, ext, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (ext[0] != -ext[1]) FAIL("ranks disagree on the iteration count");
  free(x); free(work);
  MPI_Finalize();
  return 0;
}

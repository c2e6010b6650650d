/* gmres_util.h: small serial operators shared by the GMRES tests (t300-t309): a dense
 * row-major matrix, a tridiagonal matrix, Jacobi, and a serial dots callback. */
#ifndef PARASOL_GMRES_UTIL_H
#define PARASOL_GMRES_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "error.h"
#include "gmres.h"
#include "vec.h"

#define FAIL(...) do { fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
                       fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); exit(1); } while (0)

typedef struct {
  lidx n;
  const real *A;           /* dense n x n row-major, or NULL */
  const real *lo, *di, *up;/* tridiagonal (lo[i] = A[i][i-1], up[i] = A[i][i+1]) if A NULL */
  int napply;
} test_mat;

static inline void test_apply(void *ctx, const real *x, real *y)
{
  test_mat *M = ctx;
  M->napply++;
  for (lidx i = 0; i < M->n; i++) {
    real s = 0;
    if (M->A) {
      for (lidx j = 0; j < M->n; j++) s += M->A[(size_t)i * M->n + j] * x[j];
    } else {
      s = M->di[i] * x[i];
      if (i > 0) s += M->lo[i] * x[i - 1];
      if (i + 1 < M->n) s += M->up[i] * x[i + 1];
    }
    y[i] = s;
  }
}

static inline real test_diag(const test_mat *M, lidx i)
{
  return M->A ? M->A[(size_t)i * M->n + i] : M->di[i];
}

static inline void test_jacobi(void *ctx, const real *x, real *y)
{
  test_mat *M = ctx;
  for (lidx i = 0; i < M->n; i++) y[i] = x[i] / test_diag(M, i);
}

static inline void test_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out)
{
  test_mat *M = ctx;
  vec_dots_blocked(M->n, nd, x, y, out);
}

static inline gmres_op test_op(test_mat *M, int jacobi)
{
  gmres_op op = { M->n, test_apply, jacobi ? test_jacobi : NULL, test_dots, M };
  return op;
}

/* ||b - A x|| computed independently of the solver */
static inline real test_true_residual(test_mat *M, const real *b, const real *x)
{
  real *r = malloc(sizeof *r * (size_t)(M->n ? M->n : 1)), s = 0;
  int keep = M->napply;
  test_apply(M, x, r);
  M->napply = keep;
  for (lidx i = 0; i < M->n; i++) s += (b[i] - r[i]) * (b[i] - r[i]);
  free(r);
  return sqrt(s);
}

/* run GMRES with its own work array; returns the result, aborts on a non-zero status */
static inline gmres_result test_solve(test_mat *M, int jacobi, const real *b, real *x, real rtol,
                               real atol, int restart, int max_it)
{
  gmres_op op = test_op(M, jacobi);
  gmres_opts o = { rtol, atol, restart, max_it, 0, 0 };
  gmres_result r;
  real *work = malloc(sizeof *work * gmres_work_size(M->n, restart));
  int e = gmres_solve(&op, b, x, &o, work, &r);
  free(work);
  if (e) FAIL("gmres_solve returned %d: %s", e, ps_errmsg());
  return r;
}

#endif

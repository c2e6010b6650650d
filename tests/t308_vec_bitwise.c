/* t308_vec_bitwise: vec_dot_blocked / vec_dots_blocked give the same bits for 1, 2, 3, 4
 * OpenMP threads, and equal a serial reference that sums fixed blocks of VEC_BLOCK in
 * order, each block as four interleaved partial sums (the _ref twin); maxpy equals a plain
 * loop adding the terms two at a time in k order (odd and even counts);
 * axpy/waxpy/aypx/scale/copy/set/pointwise agree with plain loops;
 * a GMRES solve of 30000 unknowns returns the same bits for 1-4 threads. */
#include <omp.h>
#include <string.h>
#include "lib/gmres_util.h"

static real dot_ref(lidx n, const real *x, const real *y)
{
  real total = 0;
  for (lidx lo = 0; lo < n; lo += VEC_BLOCK) {
    lidx hi = n < lo + VEC_BLOCK ? n : lo + VEC_BLOCK, i = lo;
    real s[4] = { 0, 0, 0, 0 };
    for (; i + 4 <= hi; i += 4)
      for (int k = 0; k < 4; k++) s[k] += x[i + k] * y[i + k];
    for (; i < hi; i++) s[0] += x[i] * y[i];
    total += (s[0] + s[1]) + (s[2] + s[3]);
  }
  return total;
}

int main(void)
{
  const lidx sizes[] = { 0, 1, 1023, 1024, 1025, 8191, 8192, 100003 };
  enum { NMAX = 100003 };
  real *x = malloc(sizeof *x * NMAX), *y = malloc(sizeof *y * NMAX), *w = malloc(sizeof *w * NMAX);
  unsigned s = 12345;
  for (lidx i = 0; i < NMAX; i++) {   /* wide magnitudes make summation order visible */
    s = s * 1103515245u + 12345u; x[i] = ((s >> 8) / 16777216.0 - 0.5) * pow(10.0, (int)(s % 13) - 6);
    s = s * 1103515245u + 12345u; y[i] = ((s >> 8) / 16777216.0 - 0.5) * pow(10.0, (int)(s % 11) - 5);
  }
  for (size_t c = 0; c < sizeof sizes / sizeof *sizes; c++) {
    lidx n = sizes[c];
    real ref = dot_ref(n, x, y);
    for (int t = 1; t <= 4; t++) {
      omp_set_num_threads(t);
      real d = vec_dot_blocked(n, x, y), dd[3];
      const real *xs[3] = { x, y, x }, *ys[3] = { y, y, x };
      vec_dots_blocked(n, 3, xs, ys, dd);
      if (memcmp(&d, &ref, sizeof d)) FAIL("n %d, %d threads: dot %.17g != ref %.17g", (int)n, t, d, ref);
      if (memcmp(&dd[0], &ref, sizeof d)) FAIL("n %d, %d threads: dots[0] %.17g != ref", (int)n, t, dd[0]);
      real yy = dot_ref(n, y, y), xx = vec_norm2sq_blocked(n, x), xxr = dot_ref(n, x, x);
      if (memcmp(&dd[1], &yy, sizeof d) || memcmp(&dd[2], &xxr, sizeof d) || memcmp(&xx, &xxr, sizeof d))
        FAIL("n %d, %d threads: batched dots differ from the reference", (int)n, t);
    }
  }
  /* a plain serial loop sums in another order: the test data must show the difference */
  real plain = 0;
  for (lidx i = 0; i < NMAX; i++) plain += x[i] * y[i];
  if (plain == dot_ref(NMAX, x, y)) fprintf(stderr, "note: plain and blocked sums agree on this data\n");

  for (int t = 1; t <= 4; t++) {
    omp_set_num_threads(t);
    lidx n = NMAX;
    for (lidx i = 0; i < n; i++) w[i] = y[i];
    vec_axpy(n, 0.5, x, w);
    for (lidx i = 0; i < n; i++) if (w[i] != y[i] + 0.5 * x[i]) FAIL("axpy [%d]", (int)i);
    vec_waxpy(n, -2.0, x, y, w);
    for (lidx i = 0; i < n; i++) if (w[i] != -2.0 * x[i] + y[i]) FAIL("waxpy [%d]", (int)i);
    vec_copy(n, y, w); vec_aypx(n, 3.0, x, w);
    for (lidx i = 0; i < n; i++) if (w[i] != x[i] + 3.0 * y[i]) FAIL("aypx [%d]", (int)i);
    vec_copy(n, x, w); vec_scale(n, 0.25, w);
    for (lidx i = 0; i < n; i++) if (w[i] != 0.25 * x[i]) FAIL("scale [%d]", (int)i);
    vec_pointwise_mult(n, x, y, w);
    for (lidx i = 0; i < n; i++) if (w[i] != x[i] * y[i]) FAIL("pointwise [%d]", (int)i);
    vec_set(n, 1.5, w);
    for (lidx i = 0; i < n; i++) if (w[i] != 1.5) FAIL("set [%d]", (int)i);
    for (int nv = 0; nv <= 5; nv++) {
      const real a[5] = { 0.5, -1.25, 3.0, 1e-3, -7.0 }, *xs[5] = { x, y, w, y, x };
      real *m = malloc(sizeof *m * NMAX);
      vec_copy(n, y, m);
      vec_maxpy(n, nv, a, xs, m);
      for (lidx i = 0; i < n; i++) {
        real r = y[i];
        int k = 0;
        for (; k + 2 <= nv; k += 2) r += a[k] * xs[k][i] + a[k + 1] * xs[k + 1][i];
        if (k < nv) r += a[k] * xs[k][i];
        if (memcmp(&r, &m[i], sizeof r)) FAIL("maxpy %d vectors, %d threads [%d]", nv, t, (int)i);
      }
      free(m);
    }
  }

  enum { NG = 30000 };
  real *lo = malloc(sizeof *lo * NG), *di = malloc(sizeof *di * NG), *up = malloc(sizeof *up * NG);
  real *b = malloc(sizeof *b * NG), *x1 = malloc(sizeof *x1 * NG), *xt = malloc(sizeof *xt * NG);
  for (lidx i = 0; i < NG; i++) { lo[i] = -1 - 0.3 * sin(i); di[i] = 3 + cos(0.1 * i); up[i] = -0.7; b[i] = x[i]; }
  test_mat M = { NG, NULL, lo, di, up, 0 };
  gmres_result r1 = { 0, 0, 0, 0 };
  for (int t = 1; t <= 4; t++) {
    omp_set_num_threads(t);
    real *xx = t == 1 ? x1 : xt;
    for (lidx i = 0; i < NG; i++) xx[i] = 0;
    gmres_result r = test_solve(&M, 1, b, xx, 1e-10, 0, 10, 200);
    if (r.reason != GMRES_CONVERGED) FAIL("GMRES %d threads: %s", t, gmres_reason_name(r.reason));
    if (t == 1) r1 = r;
    else if (memcmp(x1, xt, sizeof *x1 * NG) || r.iterations != r1.iterations || memcmp(&r.rnorm, &r1.rnorm, sizeof r.rnorm))
      FAIL("GMRES with %d threads differs from 1 thread", t);
  }
  free(x); free(y); free(w); free(lo); free(di); free(up); free(b); free(x1); free(xt);
  return 0;
}

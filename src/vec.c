/* vec.c: local vector kernels with OpenMP; fixed-block reductions (see vec.h). */
#include "vec.h"

#include <stdlib.h>
#include "error.h"

/* Below this many entries a parallel region costs more than it saves. The choice does not
 * change any result: blocks are summed by the same function either way. */
#define VEC_PAR_MIN 8192
#define VEC_STACK_PARTIALS 512

/* One block, left to right. noinline so that every thread and the serial path run the
 * very same instructions (no per-call-site contraction or reordering). */
static __attribute__((noinline)) real dot_block(lidx len, const real *x, const real *y)
{
  real s = 0;
  for (lidx i = 0; i < len; i++) s += x[i] * y[i];
  return s;
}

static lidx nblocks(lidx n) { return n > 0 ? (n + VEC_BLOCK - 1) / VEC_BLOCK : 0; }

void vec_dots_blocked(lidx n, int nd, const real *const *x, const real *const *y, real *out)
{
  lidx nb = nblocks(n);
  size_t np = (size_t)nb * (size_t)(nd > 0 ? nd : 0);
  real stack_part[VEC_STACK_PARTIALS];
  real *part = np <= VEC_STACK_PARTIALS ? stack_part : ps_malloc(np * sizeof *part);

  /* partial of vector pair k, block b at part[k * nb + b] */
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx b = 0; b < nb; b++) {
    lidx lo = b * VEC_BLOCK, len = n - lo < VEC_BLOCK ? n - lo : VEC_BLOCK;
    for (int k = 0; k < nd; k++) part[(size_t)k * nb + b] = dot_block(len, x[k] + lo, y[k] + lo);
  }
  for (int k = 0; k < nd; k++) {
    real s = 0;
    for (lidx b = 0; b < nb; b++) s += part[(size_t)k * nb + b];
    out[k] = s;
  }
  if (part != stack_part) free(part);
}

real vec_dot_blocked(lidx n, const real *x, const real *y)
{
  real out;
  vec_dots_blocked(n, 1, &x, &y, &out);
  return out;
}

real vec_norm2sq_blocked(lidx n, const real *x) { return vec_dot_blocked(n, x, x); }

void vec_set(lidx n, real a, real *x)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) x[i] = a;
}

void vec_copy(lidx n, const real *x, real *y)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = x[i];
}

void vec_scale(lidx n, real a, real *x)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) x[i] *= a;
}

void vec_axpy(lidx n, real a, const real *x, real *y)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] += a * x[i];
}

void vec_aypx(lidx n, real a, const real *x, real *y)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = x[i] + a * y[i];
}

void vec_waxpy(lidx n, real a, const real *x, const real *y, real *w)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) w[i] = a * x[i] + y[i];
}

void vec_pointwise_mult(lidx n, const real *d, const real *x, real *y)
{
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = d[i] * x[i];
}

/* vec.c: local vector kernels with OpenMP; fixed-block reductions (see vec.h). */
#include "vec.h"

#include <stdlib.h>
#include "error.h"

/* The element-wise loops carry "omp simd": the arrays may alias as far as the compiler
 * knows, so without it gcc -O2 leaves them scalar (maxpy measured 10.8 -> 6.1 us per pair
 * of 15006-entry vectors). Element-wise results do not depend on the vector width; the
 * reductions are not marked, their order is fixed by hand (dot_block).
 *
 * Below this many entries a parallel region costs more than it saves. The choice does not
 * change any result: blocks are summed by the same function either way. */
#define VEC_PAR_MIN 8192
#define VEC_STACK_PARTIALS 2048   /* 16 KiB: GMRES(30)'s 31 dots of 64 blocks */

/* One block in a fixed order: four interleaved partial sums (entry i goes to sum i mod 4,
 * the tail to sum 0), combined as (s0 + s1) + (s2 + s3). Four independent chains keep the
 * FPU busy; one chain waits on its own adds (measured 7.6 -> 3.8 us for 15006 entries).
 * The order depends only on len, so the bits do not depend on the thread count. noinline
 * so that every thread and the serial path run the very same instructions. */
static __attribute__((noinline)) real dot_block(lidx len, const real *x, const real *y)
{
  real s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  lidx i = 0;
  for (; i + 4 <= len; i += 4) {
    s0 += x[i] * y[i];
    s1 += x[i + 1] * y[i + 1];
    s2 += x[i + 2] * y[i + 2];
    s3 += x[i + 3] * y[i + 3];
  }
  for (; i < len; i++) s0 += x[i] * y[i];
  return (s0 + s1) + (s2 + s3);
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
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) x[i] = a;
}

void vec_copy(lidx n, const real *x, real *y)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = x[i];
}

void vec_scale(lidx n, real a, real *x)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) x[i] *= a;
}

void vec_axpy(lidx n, real a, const real *x, real *y)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] += a * x[i];
}

void vec_aypx(lidx n, real a, const real *x, real *y)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = x[i] + a * y[i];
}

void vec_waxpy(lidx n, real a, const real *x, const real *y, real *w)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) w[i] = a * x[i] + y[i];
}

void vec_maxpy(lidx n, int nv, const real *a, const real *const *x, real *y)
{
  /* block by block so that y's block stays in L1 while the x's stream past; per entry the
   * terms are added in k order (two at a time), whatever the thread count */
  lidx nb = nblocks(n);
  #pragma omp parallel for schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx b = 0; b < nb; b++) {
    lidx lo = b * VEC_BLOCK, hi = n - lo < VEC_BLOCK ? n : lo + VEC_BLOCK;
    int k = 0;
    for (; k + 2 <= nv; k += 2) {
      const real a0 = a[k], a1 = a[k + 1], *x0 = x[k], *x1 = x[k + 1];
      #pragma omp simd
      for (lidx i = lo; i < hi; i++) y[i] += a0 * x0[i] + a1 * x1[i];
    }
    if (k < nv) {
      const real a0 = a[k], *x0 = x[k];
      #pragma omp simd
      for (lidx i = lo; i < hi; i++) y[i] += a0 * x0[i];
    }
  }
}

void vec_pointwise_mult(lidx n, const real *d, const real *x, real *y)
{
  #pragma omp parallel for simd schedule(static) if (n >= VEC_PAR_MIN)
  for (lidx i = 0; i < n; i++) y[i] = d[i] * x[i];
}

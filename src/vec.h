/* vec.h: local vector kernels on system-mode vectors (n local entries), OpenMP inside.
 *
 * Reductions sum in FIXED blocks of VEC_BLOCK entries: each block is summed left to right
 * by one thread into its own partial, then the partials are added in block order by one
 * thread. The block boundaries depend only on n, so a dot product gives the same bits for
 * any OpenMP thread count (DESIGN §5). Global dots are the caller's business: sum these
 * local values with one MPI_Allreduce (gmres_op.dots).
 */
#ifndef PARASOL_VEC_H
#define PARASOL_VEC_H

#include "types.h"

#define VEC_BLOCK 1024     /* entries per partial sum; changing it changes the bits */

/* sum_i x[i] y[i], fixed-block order (bitwise thread-count independent) */
real vec_dot_blocked(lidx n, const real *x, const real *y);
/* out[k] = vec_dot_blocked(n, x[k], y[k]) for k < nd, one parallel region */
void vec_dots_blocked(lidx n, int nd, const real *const *x, const real *const *y, real *out);
/* sum_i x[i]^2, fixed-block order (the local part of a squared 2-norm) */
real vec_norm2sq_blocked(lidx n, const real *x);

void vec_set(lidx n, real a, real *x);                                  /* x = a */
void vec_copy(lidx n, const real *x, real *y);                          /* y = x */
void vec_scale(lidx n, real a, real *x);                                /* x = a x */
void vec_axpy(lidx n, real a, const real *x, real *y);                  /* y += a x */
void vec_aypx(lidx n, real a, const real *x, real *y);                  /* y = x + a y */
void vec_waxpy(lidx n, real a, const real *x, const real *y, real *w);  /* w = a x + y */
/* y += sum_k a[k] x[k], k < nv, in one pass over y (same bits for any thread count) */
void vec_maxpy(lidx n, int nv, const real *a, const real *const *x, real *y);
void vec_pointwise_mult(lidx n, const real *d, const real *x, real *y); /* y = d .* x */

#endif

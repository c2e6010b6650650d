/* precond.c: point and nodal block Jacobi from the element matrices (see precond.h). */
#include "precond.h"
#include "error.h"
#include "model.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int block3_inverse(const real *A, const real *dg, const unsigned char *fixed, real *out)
{
  real B[9];
  memcpy(B, A, sizeof B);
  for (int c = 0; c < 3; c++) B[4 * c] += dg[c];
  for (int c = 0; c < 3; c++)
    if (fixed[c]) {
      for (int k = 0; k < 3; k++) B[3 * c + k] = B[3 * k + c] = 0.0;
      B[4 * c] = 1.0;
    }
  /* adjugate (cofactors, transposed) and determinant */
  real C[9] = {
    B[4] * B[8] - B[5] * B[7], B[2] * B[7] - B[1] * B[8], B[1] * B[5] - B[2] * B[4],
    B[5] * B[6] - B[3] * B[8], B[0] * B[8] - B[2] * B[6], B[2] * B[3] - B[0] * B[5],
    B[3] * B[7] - B[4] * B[6], B[1] * B[6] - B[0] * B[7], B[0] * B[4] - B[1] * B[3]};
  real det = B[0] * C[0] + B[1] * C[3] + B[2] * C[6];
  real big = 0;
  for (int k = 0; k < 9; k++) big = fmax(big, fabs(B[k]));
  if (isfinite(det) && fabs(det) > 1e-12 * big * big * big) {
    for (int k = 0; k < 9; k++) out[k] = C[k] / det;
    return 0;
  }
  memset(out, 0, 9 * sizeof *out);
  for (int c = 0; c < 3; c++) out[4 * c] = B[4 * c] != 0.0 && isfinite(B[4 * c]) ? 1.0 / B[4 * c] : 1.0;
  return 1;
}

void ebe_precond_setup(ebe_precond *p, int kind, ebe_ctx *e, comm_trace *t, lidx n,
                       const real *Dg, const unsigned char *fixed)
{
  const int w = kind == PRECOND_BJACOBI ? 9 : 3;
  const lidx nloc = e->d->nloc;
  if (p->kind != kind || p->n != n) {
    free(p->inv);
    p->inv = ps_malloc((size_t)(w * nloc + 1) * sizeof(real));
    p->kind = kind;
    p->n = n;
  }
  if ((lidx)w * nloc > p->nwork) {
    free(p->work);
    p->nwork = (lidx)w * nloc;
    p->work = ps_malloc((size_t)(p->nwork + 1) * sizeof(real));
  }
  if (kind == PRECOND_BJACOBI) {
    ebe_diag_blocks(e, p->work);
    comm_globalize(t, p->work, 9);
    for (lidx l = 0; 3 * l < n; l++)
      p->singular += block3_inverse(p->work + 9 * l, Dg + 3 * l, fixed + 3 * l, p->inv + 9 * l);
  } else {
    ebe_diag(e, p->work);
    comm_globalize(t, p->work, 3);
    for (lidx i = 0; i < n; i++) {
      real dg = p->work[i] + Dg[i];
      p->inv[i] = fixed[i] || dg == 0.0 ? 1.0 : 1.0 / dg;
    }
  }
}

void ebe_precond_localize(ebe_precond *p, comm_trace *t)
{
  comm_localize(t, p->inv, p->kind == PRECOND_BJACOBI ? 9 : 3);
}

void ebe_precond_apply(const ebe_precond *p, const real *x, real *y) { ebe_precond_apply_n(p, p->n, x, y); }

void ebe_precond_apply_n(const ebe_precond *p, lidx len, const real *x, real *y)
{
  const real *M = p->inv;
  if (p->kind == PRECOND_BJACOBI) {
    for (lidx l = 0; 3 * l < len; l++) {
      const real *b = M + 9 * l, *xl = x + 3 * l;
      real *yl = y + 3 * l;
      yl[0] = b[0] * xl[0] + b[1] * xl[1] + b[2] * xl[2];
      yl[1] = b[3] * xl[0] + b[4] * xl[1] + b[5] * xl[2];
      yl[2] = b[6] * xl[0] + b[7] * xl[1] + b[8] * xl[2];
    }
  } else {
    for (lidx i = 0; i < len; i++) y[i] = M[i] * x[i];
  }
}

void ebe_precond_free(ebe_precond *p)
{
  PS_FREE(p->inv);
  PS_FREE(p->work);
  p->nwork = 0;
  p->n = 0;
}

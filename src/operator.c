/* operator.c: the system-mode vector helpers (owned dofs, global reductions) and the
 * operators GMRES runs on: K_eff applied element by element with its preconditioners, and the
 * consistent mass of the initial acceleration. */
#include "run_ctx.h"
#include "gmres.h"
#include "timing.h"
#include "vec.h"
#include "env.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------- system-mode vector helpers (owned dofs, global reductions) ---------- */

real dot_local(const real *x, const real *y, lidx n) { return vec_dot_blocked(n, x, y); }

real norm2(run_ctx *rc, const real *x)
{
  real s = dot_local(x, x, rc->n);
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, &s, 1);
  timing_stop(PH_GMRES_REDUCE);
  return sqrt(s);
}

/* ---------- GMRES operator: K_eff applied element by element ---------- */

void op_apply(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  lidx n = rc->n;
  real *xl = rc->xl, *yl = rc->yl;
  const real *Dg = rc->Dg;
  const unsigned char *fx = rc->fixed;
  /* simd: gcc -O2 keeps these selects scalar otherwise (they cost 2 % of the airbag) */
#pragma omp simd
  for (lidx i = 0; i < n; i++) xl[i] = fx[i] ? 0.0 : x[i];
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, rc->xl, 3);
  timing_stop(PH_GMRES_HALO);
  timing_start(PH_GMRES_MATVEC);
  if (rc->so.product == PRODUCT_ASSEMBLED) lbsr_apply(rc->lb, rc->xl, rc->yl);
  else ebe_apply(rc->e, rc->xl, rc->yl);
  timing_stop(PH_GMRES_MATVEC);
  timing_start(PH_GMRES_HALO);
  comm_globalize(rc->t, rc->yl, 3);
  timing_stop(PH_GMRES_HALO);
#pragma omp simd
  for (lidx i = 0; i < n; i++) y[i] = fx[i] ? x[i] : yl[i] + Dg[i] * x[i];
}

/* ---------- GMRES in element mode: one exchange per product ---------- */

int op_sum_mode(const run_ctx *rc)
{
  const int pc = rc->so.precond;
  if (rc->t->nranks == 1 || (pc != PRECOND_JACOBI && pc != PRECOND_BJACOBI)) return 0;
  const char *x = env()->exchange;
  return !(x && !strcmp(x, "two"));
}

void op_sum_localize(run_ctx *rc, const real *b)
{
  const lidx nown = rc->n / 3, nloc = rc->nl / 3;
  real *w = rc->sum9;
  for (lidx l = 0; l < nown; l++)
    for (int c = 0; c < 3; c++) {
      w[9 * l + c] = b[3 * l + c];
      w[9 * l + 3 + c] = rc->Dg[3 * l + c];
      w[9 * l + 6 + c] = rc->fixed[3 * l + c];
    }
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, w, 9);
  timing_stop(PH_GMRES_HALO);
  for (lidx l = 0; l < nloc; l++)
    for (int c = 0; c < 3; c++) {
      rc->sum_b[3 * l + c] = w[9 * l + c];
      rc->sum_Dg[3 * l + c] = w[9 * l + 3 + c];
      rc->sum_fixed[3 * l + c] = w[9 * l + 6 + c] != 0.0;
    }
}

void op_apply_sum(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  const lidx nl = rc->nl;
  real *xl = rc->xl;
  const real *Dg = rc->sum_Dg;
  const unsigned char *fx = rc->sum_fixed;
#pragma omp simd
  for (lidx i = 0; i < nl; i++) xl[i] = fx[i] ? 0.0 : x[i];
  timing_start(PH_GMRES_MATVEC);
  if (rc->so.product == PRODUCT_ASSEMBLED) lbsr_apply(rc->lb, xl, y);
  else ebe_apply(rc->e, xl, y);
  timing_stop(PH_GMRES_MATVEC);
  timing_start(PH_GMRES_HALO);
  comm_sum(rc->t, y, 3);
  timing_stop(PH_GMRES_HALO);
#pragma omp simd
  for (lidx i = 0; i < nl; i++) y[i] = fx[i] ? x[i] : y[i] + Dg[i] * x[i];
}

void op_precond_sum(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  ebe_precond_apply_n(&rc->pc, rc->nl, x, y);
  timing_stop(PH_GMRES_PRECOND);
}

void op_precond(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  ebe_precond_apply(&rc->pc, x, y);
  timing_stop(PH_GMRES_PRECOND);
}

void op_precond_amg(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  amg_apply(rc->amg, x, y);
  timing_stop(PH_GMRES_PRECOND);
}

/* Two-level: block Jacobi plus the coarse correction (coarse.h). Additive (default):
 * y = Mb^-1 x + P Ac^-1 P^T x. Multiplicative (PARASOL_COARSE_CYCLE=mult): y = Mb^-1 x,
 * then y += P Ac^-1 P^T (x - A y), one more operator product per application. */
void op_precond_twolevel(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  ebe_precond_apply(&rc->pc, x, y);
  if (rc->cs_mult && rc->cs->ok) {
    timing_stop(PH_GMRES_PRECOND);
    op_apply(rc, y, rc->pw);
    timing_start(PH_GMRES_PRECOND);
    for (lidx i = 0; i < rc->n; i++) rc->pw[i] = x[i] - rc->pw[i];
    coarse_correct(rc->cs, rc->pw, y);
  } else {
    coarse_correct(rc->cs, x, y);
  }
  timing_stop(PH_GMRES_PRECOND);
}

void op_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out)
{
  run_ctx *rc = ctx;
  vec_dots_blocked(rc->n, nd, x, y, out);
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, out, nd);
  timing_stop(PH_GMRES_REDUCE);
}


/* GMRES's scratch for GMRES(restart) on vectors of n entries, grown on demand and kept */
real *gmres_workspace(run_ctx *rc, lidx n, int restart)
{
  size_t need = gmres_work_size(n, restart);
  if (need > rc->gmres_work_n) {
    free(rc->gmres_work);
    rc->gmres_work = ps_malloc(need * sizeof(real));
    rc->gmres_work_n = need;
  }
  return rc->gmres_work;
}

/* y = sum_e dM_e (a_e + d b_e) from z = (a, b) at the owned nodes (6 per node; element mode
 * after the localize), y system mode in its first n values. Collective. */
void mass_product(run_ctx *rc, real *z, real *y)
{
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, z, 6);
  timing_stop(PH_GMRES_HALO);
  ebe_mass_apply(rc->e, z, y);
  timing_start(PH_MAT_GATHER);
  comm_globalize(rc->t, y, 3);
  timing_stop(PH_MAT_GATHER);
}

/* Consistent mass operator for the initial acceleration: y = (M_lumped + dM) x, fixed and
 * massless dofs identity; preconditioned by the lumped diagonal. */
void op_mass(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  for (lidx l = 0; 3 * l < rc->n; l++)
    for (int c = 0; c < 3; c++) {
      const lidx i = 3 * l + c;
      rc->zl[6 * l + c] = rc->fixed[i] || rc->M[i] <= 0 ? 0.0 : x[i];
      rc->zl[6 * l + 3 + c] = 0.0;
    }
  mass_product(rc, rc->zl, rc->ml);
  for (lidx i = 0; i < rc->n; i++)
    y[i] = rc->fixed[i] || rc->M[i] <= 0 ? x[i] : rc->M[i] * x[i] + rc->ml[i];
}

void op_mass_precond(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  for (lidx i = 0; i < rc->n; i++) y[i] = rc->fixed[i] || rc->M[i] <= 0 ? x[i] : x[i] / rc->M[i];
}

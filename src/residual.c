/* residual.c: the state of an increment's iterate: nodal loads, kinematics, the residual G
 * (collective), the absurd-state test, and the initial acceleration of a step. */
#include "run_ctx.h"
#include "gmres.h"
#include "timing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------- loads ---------- */

void nodal_loads(run_ctx *rc, real t, real ramp, real *P)
{
  memset(P, 0, (size_t)rc->n * sizeof(real));
  for (int k = 0; k < rc->ngrav; k++) {
    real a = rc->gamp[k] >= 0 ? model_amplitude(rc->m, rc->gamp[k], t) : ramp;
    for (lidx i = 0; i < rc->n; i++) P[i] += a * rc->Gv[k][i];
  }
  for (gidx k = 0; k < rc->ncl; k++) {
    real a = rc->cl_amp[k] >= 0 ? model_amplitude(rc->m, rc->cl_amp[k], t) : ramp;
    P[rc->cl_dof[k]] += a * rc->cl_val[k];
  }
}

/* kinematics of the iterate: a1, v1 from u1 (owned dofs) */
void kinematics(run_ctx *rc)
{
  if (rc->dynamic) hht_kinematics(&rc->hp, rc->n, rc->u0, rc->v0, rc->a0, rc->u1, rc->v1, rc->a1);
}

/* Residual G at the iterate (system mode), element matrices if want_K. Collective. */
int residual(run_ctx *rc, int want_K)
{
  const real w = rc->dynamic ? 1.0 + rc->alpha : 1.0;
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, rc->u1, 3);
  if (rc->dynamic) comm_localize(rc->t, rc->v1, 3);
  timing_stop(PH_GMRES_HALO);
  int st = ebe_force_for_elems(rc->e, rc->u1, rc->v1, w, rc->dynamic ? rc->cv : 0.0, want_K, rc->F);
  /* fault injection for the collective-failure tests: this rank "meets an inverted
   * element" on the first attempt of one increment */
  if (rc->rank == rc->inject_rank && rc->inc_global + 1 == rc->inject_inc) {
    st = KERN_INVERTED;
    rc->inject_rank = -1;
  }
  timing_start(PH_MAT_GATHER);
  comm_globalize(rc->t, rc->F, 3);
  timing_stop(PH_MAT_GATHER);
  timing_count(CNT_ELEM_EVALS, rc->d->nelem);
  if (want_K) timing_count(CNT_MATRIX_PASSES, 1);
  if (want_K && rc->so.tangent == TANGENT_AUTO) ebe_state_diff(rc->e, EBE_SNAP_MATRICES, 1, NULL);
  if (rc->dynamic) {
    hht_residual(&rc->hp, rc->n, rc->F, rc->Pn, rc->M, rc->C, rc->a1, rc->v1, rc->v0, rc->Q0, rc->fixed, rc->G);
    if (rc->consistent) {   /* + dM a1 + dC ((1+alpha) v1 - alpha v0), dC = d dM per element */
      for (lidx l = 0; 3 * l < rc->n; l++)
        for (int c = 0; c < 3; c++) {
          const lidx i = 3 * l + c;
          rc->zl[6 * l + c] = rc->a1[i];
          rc->zl[6 * l + 3 + c] = w * rc->v1[i] - rc->alpha * rc->v0[i];
        }
      mass_product(rc, rc->zl, rc->ml);
      for (lidx i = 0; i < rc->n; i++) if (!rc->fixed[i]) rc->G[i] += rc->ml[i];
    }
  } else
    for (lidx i = 0; i < rc->n; i++) rc->G[i] = rc->fixed[i] ? 0.0 : rc->F[i] - rc->Pn[i];
  return comm_allreduce_int_max(rc->t, st);
}

void absurd_setup(run_ctx *rc)
{
  timing_start(PH_SETUP);
  enclosure_find(rc->m, HHT_INSIDE_OUT, &rc->encl);
  rc->absurd_red = vec(4 + 2 * rc->encl.nsurf);
  timing_stop(PH_SETUP);
}

void absurd_free(run_ctx *rc)
{
  enclosure_free(&rc->encl);
  free(rc->absurd_red);
}

/* A converged state whose nodes spread beyond HHT_ABSURD times the model's size (its
 * reference bounding-box diagonal) from their mean displacement is no answer: the increment
 * fails (cut back, then exit 2 with the reason) instead of being written out. The mean is
 * taken out so that a rigid translation (a payload falling far) stays an answer. Nor is one
 * where a closed pressure-loaded surface turned inside out or, blown up by its pressure,
 * collapsed (enclosure.h): its volumes and areas ride on the mean's reduction, one pass over
 * the rank's surface elements; rc->absurd_why says which. Collective. */
int absurd(run_ctx *rc)
{
  timing_start(PH_CONVERGENCE);
  const int nv = 2 * rc->encl.nsurf;
  real *sum = rc->absurd_red, umax = 0;
  for (int k = 0; k < 4 + nv; k++) sum[k] = 0;
  sum[3] = (real)(rc->n / 3);
  for (lidx i = 0; i < rc->n; i++) sum[i % 3] += rc->u1[i];
  enclosure_volumes_local(&rc->encl, rc->d, rc->u1, sum + 4);
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, sum, 4 + nv);
  timing_stop(PH_GMRES_REDUCE);
  for (lidx i = 0; i < rc->n; i++) umax = fmax(umax, fabs(rc->u1[i] - sum[i % 3] / fmax(sum[3], 1)));
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_max(rc->t, &umax, 1);
  timing_stop(PH_GMRES_REDUCE);
  timing_stop(PH_CONVERGENCE);
  if (!(umax <= HHT_ABSURD * rc->model_size)) {
    snprintf(rc->absurd_why, sizeof rc->absurd_why, "nodes spread beyond " HHT_ABSURD_TEXT " times the model's size");
    return 1;
  }
  return enclosure_inside_out(&rc->encl, rc->step_of_so, HHT_INSIDE_OUT, HHT_COLLAPSED, sum + 4, rc->absurd_why,
                              sizeof rc->absurd_why) >= 0;
}

void initial_acceleration(run_ctx *rc, real t, real ramp)
{
  timing_start(PH_INIT_ACCEL);
  ebe_set_time(rc->e, rc->m, t, ramp);
  nodal_loads(rc, t, ramp, rc->Pn);
  comm_localize(rc->t, rc->u0, 3);
  comm_localize(rc->t, rc->v0, 3);
  ebe_force_for_elems(rc->e, rc->u0, rc->v0, 1.0, 0.0, 0, rc->F);
  comm_globalize(rc->t, rc->F, 3);
  for (lidx i = 0; i < rc->n; i++) {
    rc->Q0[i] = rc->F[i] - rc->Pn[i];
    rc->a0[i] = (rc->fixed[i] || rc->M[i] <= 0) ? 0.0 : -(rc->Q0[i] + rc->C[i] * rc->v0[i]) / rc->M[i];
  }
  if (rc->consistent) {
    /* (M_lumped + dM) a0 = -(Q0 + C v0 + dC v0): GMRES on the mass (its condition number is
     * a few, so a handful of iterations), started from the lumped answer */
    for (lidx l = 0; 3 * l < rc->n; l++)
      for (int c = 0; c < 3; c++) { rc->zl[6 * l + c] = 0.0; rc->zl[6 * l + 3 + c] = rc->v0[3 * l + c]; }
    mass_product(rc, rc->zl, rc->ml);
    for (lidx i = 0; i < rc->n; i++)
      rc->gwork[i] = (rc->fixed[i] || rc->M[i] <= 0) ? 0.0 : -(rc->Q0[i] + rc->C[i] * rc->v0[i] + rc->ml[i]);
    gmres_op op = {rc->n, op_mass, op_mass_precond, op_dots, rc};
    gmres_opts go = {1e-13, 0.0, 30, 300, 0, 0};
    gmres_result gr;
    gmres_solve(&op, rc->gwork, rc->a0, &go, gmres_workspace(rc, rc->n, go.restart), &gr);
  }
  timing_stop(PH_INIT_ACCEL);
}

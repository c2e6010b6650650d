/* energy.c: the energy balance of OUT/energy.csv and the reaction forces of the histories. */
#include "run_ctx.h"

#include <string.h>

/* Energy balance (docs/OUTPUT.md, docs/THEORY.md). The forces of a converged state u, v (element
 * mode, localized) whose Q = R - P (system mode) is known, at the load magnitudes in force:
 * applied P = P_elem + Pn (pressure, drag, gravity, point loads), internal R = Q + P, damping
 * D = C v (lumped). Collective. */
static void energy_forces(run_ctx *rc, const real *u, const real *v, const real *Q, real *R, real *P, real *D)
{
  ebe_load_for_elems(rc->e, u, v, rc->en_Pe);
  comm_globalize(rc->t, rc->en_Pe, 3);
  for (lidx i = 0; i < rc->n; i++) {
    P[i] = rc->en_Pe[i] + rc->Pn[i];
    R[i] = Q[i] + P[i];
    D[i] = rc->dynamic ? rc->C[i] * v[i] : 0.0;
  }
  if (rc->rate) {   /* collective: the same on every rank */
    /* BETA damping: R holds the damping stress's forces too; they go to D, and R keeps the
     * elastic forces of a pass without them (the element loads as above) */
    if (!rc->en_Fel) rc->en_Fel = vec(rc->nl);
    ebe_set_rate(rc->e, 0);
    ebe_force_for_elems(rc->e, u, v, 1.0, 0.0, 0, rc->en_Fel);
    ebe_set_rate(rc->e, 1);
    comm_globalize(rc->t, rc->en_Fel, 3);
    for (lidx i = 0; i < rc->n; i++) {
      const real rel = rc->en_Fel[i] + rc->en_Pe[i];
      D[i] += R[i] - rel;
      R[i] = rel;
    }
  }
}

/* Step start: the forces of the converged state u0, v0 at step time 0 (Q0 holds R - P there). */
void energy_start(run_ctx *rc)
{
  if (!rc->en_R) return;
  energy_forces(rc, rc->u0, rc->v0, rc->Q0, rc->en_R, rc->en_P, rc->en_D);
  real ke = 0;
  if (rc->dynamic)
    for (lidx i = 0; i < rc->n; i++) ke += 0.5 * rc->M[i] * rc->v0[i] * rc->v0[i];
  comm_allreduce_sum(rc->t, &ke, 1);
  rc->en_ke0 = ke;
  rc->en_wint = rc->en_wext = rc->en_wdamp = 0;
}

/* An accepted increment u0 -> u1 whose Q1 = R - P is in Q0 already (before u1, v1 are taken):
 * the trapezoidal works of the three forces over u1 - u0 at the free dofs, the kinetic energy
 * of v1, one row at time t. */
void energy_accept(run_ctx *rc, real t)
{
  if (!rc->en_R) return;
  real *R1 = rc->gwork, *P1 = rc->du, *D1 = rc->G;   /* free after the increment converged */
  energy_forces(rc, rc->u1, rc->v1, rc->Q0, R1, P1, D1);
  real s[4] = {0, 0, 0, 0};
  for (lidx i = 0; i < rc->n; i++) {
    if (rc->dynamic) s[3] += 0.5 * rc->M[i] * rc->v1[i] * rc->v1[i];
    if (rc->fixed[i]) continue;
    const real du = rc->u1[i] - rc->u0[i];
    s[0] += 0.5 * (rc->en_R[i] + R1[i]) * du;
    s[1] += 0.5 * (rc->en_P[i] + P1[i]) * du;
    s[2] += 0.5 * (rc->en_D[i] + D1[i]) * du;
  }
  comm_allreduce_sum(rc->t, s, 4);
  rc->en_wint += s[0]; rc->en_wext += s[1]; rc->en_wdamp += s[2];
  memcpy(rc->en_R, R1, (size_t)rc->n * sizeof(real));
  memcpy(rc->en_P, P1, (size_t)rc->n * sizeof(real));
  memcpy(rc->en_D, D1, (size_t)rc->n * sizeof(real));
  if (rc->energy_log) {
    const real bal = s[3] + rc->en_wint + rc->en_wdamp - rc->en_wext - rc->en_ke0;
    csvlog_row(rc->energy_log, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, s[3], rc->en_wint, rc->en_wext,
               rc->en_wdamp, bal);
  }
}

/* Reaction forces of the accepted state (u0, v0, a0 just taken from the increment; F and Pn
 * of its last evaluation): what the supports apply to the structure,
 * RF = M a + C v + R(u, v) - P(u, v, t) at the fixed dofs (statics: R - lambda P), so that the
 * applied loads plus the reactions balance the inertia and damping forces. Free dofs: 0. With
 * MASS=CONSISTENT the consistent part is that of the HHT-weighted velocity, as in the residual. */
void reaction_forces(run_ctx *rc)
{
  const real w = rc->dynamic ? 1.0 + rc->alpha : 1.0;
  for (lidx i = 0; i < rc->n; i++) {
    if (!rc->fixed[i]) { rc->rf[i] = 0.0; continue; }
    real r = rc->F[i] / w - rc->Pn[i];
    if (rc->dynamic) r += rc->M[i] * rc->a0[i] + rc->C[i] * rc->v0[i] + (rc->consistent ? rc->ml[i] : 0.0);
    rc->rf[i] = r;
  }
}

/* hht.c: the HHT-alpha algebra of hht.h (pure functions on system-mode arrays; the time
 * loop that uses them is driver.c, its Newton solve newton.c).
 *
 * Dynamic (HHT-alpha, alpha in [-1/3, 0], beta = (1-alpha)^2/4, gamma = (1-2alpha)/2):
 *   G(u1) = M a1 + (1+alpha) C v1 - alpha C v0 + (1+alpha) Q(u1, v1) - alpha Q0 = 0
 *   Q(u, v) = R(u) - P(u, v, t)  (internal minus external; pressure follows the surface,
 *   drag depends on v), Q0 = Q at the start of the increment,
 *   a1 = (u1 - u0 - dt v0) / (beta dt^2) - (1/(2 beta) - 1) a0,
 *   v1 = v0 + dt [(1 - gamma) a0 + gamma a1].
 *   With da1/du1 = 1/(beta dt^2) and dv1/du1 = gamma/(beta dt) the Newton matrix is
 *   K_eff = M/(beta dt^2) + (1+alpha) gamma/(beta dt) (C + C_drag) + (1+alpha) (K + K_load)
 *   (the study's Eq. 8 prints the damping term over dt^2; consistent linearization gives dt).
 *   Predictor (PREDICTOR=): Newmark's, u1 = u0 + dt v0 + (1/2 - beta) dt^2 a0 (the default),
 *   or the study's Taylor step u1 = u0 + dt v0 + dt^2/2 a0 (hht_predict).
 * Static: G(u) = R(u) - lambda P(u) with lambda = t/T for loads without an amplitude.
 * M and C = d M are lumped by default (diagonal, per node: the nodal part added in the
 * matrix-vector product); MASS=CONSISTENT puts the consistent mass's off-diagonal part
 * dM into the element matrices. Element matrices hold the rest. */
#include "hht.h"

#include <math.h>

real hht_ew_forcing(int k, real rn, real rn_prev, real eta_prev, real floor, real rn_conv)
{
  real e = 0.1;
  if (k > 0) {
    real r = rn / rn_prev;
    e = 0.9 * r * r;
    real sg = 0.9 * eta_prev * eta_prev;
    if (sg > 0.1) e = fmax(e, sg);
  }
  real eta = fmin(0.1, fmax(e, floor));
  if (rn <= rn_conv) eta = fmax(eta, 0.5);
  return eta;
}

hht_params hht_params_make(real alpha, real dt)
{
  hht_params p;
  p.alpha = alpha; p.dt = dt;
  p.beta = 0.25 * (1 - alpha) * (1 - alpha);
  p.gamma = 0.5 * (1 - 2 * alpha);
  p.ca = 1.0 / (p.beta * dt * dt);
  p.cv = p.gamma / (p.beta * dt);
  return p;
}

void hht_predict(const hht_params *p, int newmark, lidx n, const real *u0, const real *v0,
                 const real *a0, const unsigned char *fixed, const real *fixval, real *u1)
{
  const real ca = (newmark ? 0.5 - p->beta : 0.5) * p->dt * p->dt;
  for (lidx i = 0; i < n; i++)
    u1[i] = fixed && fixed[i] ? fixval[i] : u0[i] + p->dt * v0[i] + ca * a0[i];
}

void hht_kinematics(const hht_params *p, lidx n, const real *u0, const real *v0, const real *a0,
                    const real *u1, real *v1, real *a1)
{
  const real b = p->beta, g = p->gamma, dt = p->dt;
  for (lidx i = 0; i < n; i++) {
    a1[i] = (u1[i] - u0[i] - dt * v0[i]) / (b * dt * dt) - (0.5 / b - 1.0) * a0[i];
    v1[i] = v0[i] + dt * ((1.0 - g) * a0[i] + g * a1[i]);
  }
}

void hht_residual(const hht_params *p, lidx n, const real *F, const real *P, const real *M,
                  const real *C, const real *a1, const real *v1, const real *v0, const real *Q0,
                  const unsigned char *fixed, real *G)
{
  const real w = 1.0 + p->alpha;
  for (lidx i = 0; i < n; i++) {
    real g = F[i] - w * P[i] + M[i] * a1[i] + w * C[i] * v1[i] - p->alpha * (C[i] * v0[i] + Q0[i]);
    G[i] = fixed && fixed[i] ? 0.0 : g;
  }
}

void hht_nodal_diagonal(const hht_params *p, lidx n, const real *M, const real *C, real *Dg)
{
  for (lidx i = 0; i < n; i++) Dg[i] = M[i] * p->ca + (1.0 + p->alpha) * p->cv * C[i];
}

real hht_local_error2(const hht_params *p, lidx n, const real *a0, const real *a1, const unsigned char *fixed)
{
  const real c = p->dt * p->dt * (p->beta - 1.0 / 6.0);
  real s = 0;
  for (lidx i = 0; i < n; i++) {
    if (fixed && fixed[i]) continue;
    const real e = c * (a1[i] - a0[i]);
    s += e * e;
  }
  return s;
}

real hht_dt_factor(real r, int newton_its, int max_iter, int target, int cut)
{
  real f = r > 0 ? 0.9 * pow(r, -1.0 / 3.0) : HHT_DT_GROW;
  f = fmin(HHT_DT_GROW, fmax(HHT_DT_SHRINK, f));
  if (cut || 2 * newton_its > max_iter) f = fmin(f, 1.0);
  if (target > 0 && newton_its > target) f = fmin(f, fmax(HHT_DT_SHRINK, (real)target / newton_its));
  return f;
}

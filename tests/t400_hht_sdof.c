/* t400_hht_sdof: the driver's HHT-alpha algebra on a linear single-DOF oscillator equals
 * the exact discrete recurrence (solved independently as a 3x3 linear system per step)
 * to 1e-12 for alpha = 0, -0.1, -1/3, from either predictor (Newmark and Taylor), and the
 * spectral radius of the amplification matrix at Omega -> infinity equals (1+alpha)/(1-alpha);
 * the predictors' first iterates give a1 = 0 (Newmark) and a1 = a0 (Taylor); the
 * Eisenstat-Walker forcing term: 0.1 first, 0.9 (r/r_prev)^2 after, its safeguard, cap and
 * floor, and at least 0.5 once the residual meets Newton's tolerance; the automatic increments'
 * factor: 0.9 r^-1/3, NEWTON TARGET's bound and its floor, no growth after a cut-back or past
 * half of MAX ITER. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "hht.h"

#define FAIL(...) do { fprintf(stderr, "t400: " __VA_ARGS__); fputc('\n', stderr); exit(1); } while (0)

/* One step of the driver's algebra: predictor, Newton on G(u1) = 0 with the exact tangent
 * (linear problem: converges in one correction; a second one must change nothing). */
static int newmark_pred = 1;

static void driver_step(real alpha, real dt, real m, real c, real k, real *u, real *v, real *a)
{
  hht_params p = hht_params_make(alpha, dt);
  real u1, v1, a1, F, G, P = 0, Q0 = k * u[0], Dg;
  hht_predict(&p, newmark_pred, 1, u, v, a, NULL, NULL, &u1);
  hht_nodal_diagonal(&p, 1, &m, &c, &Dg);
  for (int it = 0; it < 2; it++) {
    hht_kinematics(&p, 1, u, v, a, &u1, &v1, &a1);
    F = (1 + alpha) * k * u1;
    hht_residual(&p, 1, &F, &P, &m, &c, &a1, &v1, v, &Q0, NULL, &G);
    u1 -= G / (Dg + (1 + alpha) * k);
  }
  hht_kinematics(&p, 1, u, v, a, &u1, &v1, &a1);
  *u = u1; *v = v1; *a = a1;
}

/* Exact recurrence: unknowns (u1, v1, a1) from the three HHT equations. */
static void exact_step(real alpha, real dt, real m, real c, real k, real *u, real *v, real *a)
{
  real b = 0.25 * (1 - alpha) * (1 - alpha), g = 0.5 * (1 - 2 * alpha);
  /* rows: m a1 + (1+al)(c v1 + k u1) = al (c v0 + k u0)
           u1 - dt^2 b a1 = u0 + dt v0 + dt^2 (1/2 - b) a0
           v1 - dt g a1   = v0 + dt (1-g) a0 */
  real A[3][4] = {
    {(1 + alpha) * k, (1 + alpha) * c, m, alpha * (c * *v + k * *u)},
    {1, 0, -dt * dt * b, *u + dt * *v + dt * dt * (0.5 - b) * *a},
    {0, 1, -dt * g, *v + dt * (1 - g) * *a}};
  for (int i = 0; i < 3; i++) {       /* Gaussian elimination with partial pivoting */
    int piv = i;
    for (int r = i + 1; r < 3; r++) if (fabs(A[r][i]) > fabs(A[piv][i])) piv = r;
    for (int cc = 0; cc < 4; cc++) { real t = A[i][cc]; A[i][cc] = A[piv][cc]; A[piv][cc] = t; }
    for (int r = 0; r < 3; r++) {
      if (r == i) continue;
      real f = A[r][i] / A[i][i];
      for (int cc = 0; cc < 4; cc++) A[r][cc] -= f * A[i][cc];
    }
  }
  *u = A[0][3] / A[0][0]; *v = A[1][3] / A[1][1]; *a = A[2][3] / A[2][2];
}

/* spectral radius of a real 3x3 matrix: roots of its characteristic polynomial */
static real spectral_radius3(real M[3][3])
{
  real tr = M[0][0] + M[1][1] + M[2][2];
  real s2 = M[0][0] * M[1][1] - M[0][1] * M[1][0] + M[0][0] * M[2][2] - M[0][2] * M[2][0] +
            M[1][1] * M[2][2] - M[1][2] * M[2][1];
  real det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  /* lambda^3 - tr lambda^2 + s2 lambda - det = 0, Durand-Kerner */
  double complex z[3] = {0.4 + 0.9 * I, -0.7 + 0.3 * I, 0.2 - 0.5 * I};
  for (int it = 0; it < 500; it++)
    for (int i = 0; i < 3; i++) {
      double complex p = ((z[i] - tr) * z[i] + s2) * z[i] - det, q = 1;
      for (int j = 0; j < 3; j++) if (j != i) q *= z[i] - z[j];
      z[i] -= p / q;
    }
  real r = 0;
  for (int i = 0; i < 3; i++) if (cabs(z[i]) > r) r = cabs(z[i]);
  return r;
}

static void check_forcing(void)
{
  const real fl = 1e-6;
  struct { int k; real rn, rp, ep, conv, want; } c[] = {
    {0, 1.0, 0.0, 0.0, 1e-9, 0.1},            /* first iteration */
    {1, 0.1, 1.0, 0.1, 1e-9, 0.009},          /* 0.9 (0.1)^2, safeguard 0.009 < 0.1 unused */
    {1, 1e-4, 1.0, 0.1, 1e-12, 1e-6},         /* 0.9 (1e-4)^2 = 9e-9: below the floor */
    {1, 0.5, 1.0, 0.1, 1e-9, 0.1},            /* slow progress: 0.225, capped at 0.1 */
    {1, 1e-6, 1.0, 1e-4, 1e-9, 1e-6},         /* 9e-13: the floor GMRES TOL */
    {0, 1e-7, 0.0, 0.0, 1e-6, 0.5},           /* residual already within Newton's tolerance */
    {2, 1e-8, 1e-6, 0.01, 1e-6, 0.5},
  };
  for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
    real e = hht_ew_forcing(c[i].k, c[i].rn, c[i].rp, c[i].ep, fl, c[i].conv);
    if (fabs(e - c[i].want) > 1e-12 * c[i].want) FAIL("forcing case %zu: %.17g, want %.17g", i, e, c[i].want);
  }
  /* the safeguard: eta_prev 0.5 gives 0.225 > 0.1, so even a fast residual drop keeps 0.225,
   * then the cap 0.1 */
  if (hht_ew_forcing(1, 1e-3, 1.0, 0.5, fl, 1e-9) != 0.1) FAIL("safeguard/cap");
}

static void check_factor(void)
{
  /* the factor: error alone, capped by the target, no growth after a cut or a hard Newton */
  if (fabs(hht_dt_factor(0.125, 3, 20, 3, 0) - 1.8) > 1e-15) FAIL("factor: 0.9 r^-1/3 at r = 1/8");
  if (hht_dt_factor(0.125, 6, 20, 3, 0) != 0.5) FAIL("factor: target 3 / 6 iterations");
  if (hht_dt_factor(0.125, 20, 20, 3, 0) != HHT_DT_SHRINK) FAIL("factor: the target's bound floors at 1/4");
  if (hht_dt_factor(0.125, 6, 20, 0, 1) != 1.0) FAIL("factor: no growth after a cut-back");
  if (hht_dt_factor(0.125, 11, 20, 0, 0) != 1.0) FAIL("factor: no growth past half of MAX ITER");
}

int main(void)
{
  check_forcing();
  check_factor();
  /* the predictors' first iterates */
  for (int pr = 0; pr < 2; pr++) {
    hht_params p = hht_params_make(-0.2, 0.01);
    real u0 = 0.3, v0 = -1.5, a0 = 40.0, u1, v1, a1;
    hht_predict(&p, pr, 1, &u0, &v0, &a0, NULL, NULL, &u1);
    hht_kinematics(&p, 1, &u0, &v0, &a0, &u1, &v1, &a1);
    real want = pr ? 0.0 : a0;
    if (fabs(a1 - want) > 1e-9 * fabs(a0)) FAIL("%s predictor: a1 = %.17g, want %g", pr ? "Newmark" : "Taylor", a1, want);
    unsigned char fx = 1;
    real fv = 0.25;
    hht_predict(&p, pr, 1, &u0, &v0, &a0, &fx, &fv, &u1);
    if (u1 != fv) FAIL("predictor ignores a fixed dof's value");
  }
  const real alphas[3] = {0.0, -0.1, -1.0 / 3.0};
  for (newmark_pred = 0; newmark_pred < 2; newmark_pred++)
  for (int ia = 0; ia < 3; ia++) {
    real al = alphas[ia], m = 2.0, c = 0.3, k = 50.0, dt = 0.05;
    real u = 0.01, v = -0.2, a = (-(c * v) - k * u) / m;
    real ue = u, ve = v, ae = a, umax = 0;
    for (int n = 0; n < 2000; n++) {
      driver_step(al, dt, m, c, k, &u, &v, &a);
      exact_step(al, dt, m, c, k, &ue, &ve, &ae);
      if (fabs(ue) > umax) umax = fabs(ue);
      if (fabs(u - ue) > 1e-12 * fmax(umax, 1e-30) || fabs(v - ve) > 1e-12 * fmax(fabs(ve), 1e-3) * 10)
        FAIL("alpha=%g (%s predictor) step %d: driver u=%.17g v=%.17g, exact u=%.17g v=%.17g", al,
             newmark_pred ? "Newmark" : "Taylor", n, u, v, ue, ve);
    }
    /* amplification matrix at Omega = omega dt -> infinity (k/m = 1e16, dt = 1), from the driver */
    real A[3][3];
    for (int j = 0; j < 3; j++) {
      real s[3] = {0, 0, 0};
      s[j] = 1;
      driver_step(al, 1.0, 1.0, 0.0, 1e16, &s[0], &s[1], &s[2]);
      for (int i = 0; i < 3; i++) A[i][j] = s[i];
    }
    /* at alpha = -1/3 the principal roots coincide (a double root), so round-off in A
     * moves them by ~sqrt(eps): 1e-5 still separates every alpha's radius clearly */
    real rho = spectral_radius3(A), expect = (1 + al) / (1 - al);
    if (fabs(rho - expect) > 1e-5) FAIL("alpha=%g: spectral radius %.12g, expected %.12g", al, rho, expect);
  }
  return 0;
}

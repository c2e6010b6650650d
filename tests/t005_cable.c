/* t005_cable: T3D2 analytic force N = E A Eg l/L along the chord, tangent = central finite
 * difference (taut, and compressed without tension-only), tension-only compressed cable gives
 * zero force and zero stiffness with the slack flag, rigid rotation of an unstretched cable
 * gives zero force, degenerate length -> KERN_INVERTED, NaN -> KERN_NONFINITE. */
#include "lib/kernel_util.h"

static real fd_err(const real *X, const real *u, const cable_sec *s)
{
  real r[6], K[36], Kfd[36], rp[6], rm[6], up[6];
  cable_force_elem(X, u, s, r, K, NULL);
  const real h = 1e-6;
  for (int q = 0; q < 6; q++) {
    memcpy(up, u, sizeof up);
    up[q] += h; cable_force_elem(X, up, s, rp, NULL, NULL);
    up[q] = u[q] - h; cable_force_elem(X, up, s, rm, NULL, NULL);
    for (int p = 0; p < 6; p++) Kfd[6 * p + q] = (rp[p] - rm[p]) / (2 * h);
  }
  return diffnorm(36, K, Kfd) / norm(36, K);
}

int main(void)
{
  const real X[6] = {0.3, -0.2, 1.0, 1.1, 0.5, 0.4};
  const real L = sqrt(0.8 * 0.8 + 0.7 * 0.7 + 0.6 * 0.6);
  cable_sec s = {2.068e8, 4.65e-5, 900, 1, 0};
  real u[6] = {0.01, -0.02, 0.005, 0.05, 0.03, -0.04}, r[6], K[36];
  int slack = -1;
  EXPECT(cable_force_elem(X, u, &s, r, K, &slack) == KERN_OK, "rc");
  real d[3], l = 0;
  for (int i = 0; i < 3; i++) { d[i] = X[3 + i] + u[3 + i] - X[i] - u[i]; l += d[i] * d[i]; }
  l = sqrt(l);
  const real Eg = (l * l - L * L) / (2 * L * L), N = s.E * s.A * Eg * l / L;
  EXPECT(Eg > 0 && slack == 0, "setup: stretched, slack %d", slack);
  for (int i = 0; i < 3; i++) {
    EXPECT(fabs(r[3 + i] - N * d[i] / l) < 1e-10 * N, "node 2 force %d: %.12g, want %.12g", i, r[3 + i], N * d[i] / l);
    EXPECT(fabs(r[i] + N * d[i] / l) < 1e-10 * N, "node 1 force %d", i);
  }
  real err = fd_err(X, u, &s);
  EXPECT(err < 1e-6, "taut tangent: %.3e", err);
  /* compressed */
  real uc[6] = {0.1, 0.05, 0.1, -0.1, -0.1, -0.05};
  EXPECT(cable_force_elem(X, uc, &s, r, K, &slack) == KERN_OK && slack == 1, "compressed: slack flag %d", slack);
  EXPECT(norm(6, r) == 0 && norm(36, K) == 0, "compressed tension-only cable: force %.3e stiffness %.3e", norm(6, r), norm(36, K));
  s.tension_only = 0;
  cable_force_elem(X, uc, &s, r, K, &slack);
  EXPECT(slack == 0 && r[3] * (X[3] - X[0]) + r[4] * (X[4] - X[1]) + r[5] * (X[5] - X[2]) < 0, "compressed plain cable should push");
  err = fd_err(X, uc, &s);
  EXPECT(err < 1e-6, "compressed tangent: %.3e", err);
  /* rigid rotation (90 degrees about z, about node 1) of an unstretched cable */
  real ur[6] = {0, 0, 0, 0, 0, 0};
  const real dx = X[3] - X[0], dy = X[4] - X[1];
  ur[3] = -dy - dx; ur[4] = dx - dy;
  cable_force_elem(X, ur, &s, r, K, NULL);
  EXPECT(norm(6, r) < 1e-12 * s.E * s.A, "rigid rotation: |r| = %.3e", norm(6, r));
  /* failures */
  const real Xd[6] = {1, 2, 3, 1, 2, 3};
  EXPECT(cable_force_elem(Xd, u, &s, r, K, NULL) == KERN_INVERTED, "zero length not flagged");
  real un[6] = {0, 0, NAN, 0, 0, 0};
  EXPECT(cable_force_elem(X, un, &s, r, K, NULL) == KERN_NONFINITE, "NaN not flagged");
  un[2] = INFINITY;
  EXPECT(cable_force_elem(X, un, &s, r, K, NULL) == KERN_NONFINITE, "Inf not flagged");
  return nfail ? 1 : 0;
}

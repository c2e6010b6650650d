/* t005_cable: T3D2 analytic force N = E A Eg l/L along the chord, tangent = central finite
 * difference (taut, and compressed without tension-only), tension-only compressed cable gives
 * zero force and zero stiffness with the slack flag, rigid rotation of an unstretched cable
 * gives zero force, degenerate length -> KERN_INVERTED, NaN -> KERN_NONFINITE. */
/* ---- test helpers (each kernel test carries its own copy: tests are single files) ---- */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "../kernels/kernel.h"

static int nfail = 0;
#define EXPECT(cond, ...) do { if (!(cond)) { nfail++; printf("%s:%d: ", __FILE__, __LINE__); \
  printf(__VA_ARGS__); printf("\n"); } } while (0)

static unsigned long long rng_state = 88172645463325252ull;
static __attribute__((unused)) real rnd(void) /* uniform in [-1, 1) */
{
  rng_state ^= rng_state << 13; rng_state ^= rng_state >> 7; rng_state ^= rng_state << 17;
  return (real)(rng_state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}
static __attribute__((unused)) real norm(int n, const real *a)
{ real s = 0; for (int i = 0; i < n; i++) s += a[i] * a[i]; return sqrt(s); }
static __attribute__((unused)) real diffnorm(int n, const real *a, const real *b)
{ real s = 0; for (int i = 0; i < n; i++) s += (a[i] - b[i]) * (a[i] - b[i]); return sqrt(s); }

/* rotation matrix from an axis (normalized here) and an angle */
static __attribute__((unused)) void rotation(real ax, real ay, real az, real ang, real Q[9])
{
  const real l = sqrt(ax * ax + ay * ay + az * az); ax /= l; ay /= l; az /= l;
  const real c = cos(ang), s = sin(ang), C = 1 - c;
  const real q[9] = {c + ax * ax * C, ax * ay * C - az * s, ax * az * C + ay * s,
                     ay * ax * C + az * s, c + ay * ay * C, ay * az * C - ax * s,
                     az * ax * C - ay * s, az * ay * C + ax * s, c + az * az * C};
  memcpy(Q, q, sizeof q);
}
static __attribute__((unused)) void matvec3(const real Q[9], const real *v, real *w)
{ for (int i = 0; i < 3; i++) w[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2]; }

/* parametric node positions of a membrane type (T3: unit triangle, Q4/Q9: [-1,1]^2) */
static __attribute__((unused)) void node_params(int type, real *xi, real *eta)
{
  static const real t3[6] = {0, 0, 1, 0, 0, 1};
  static const real q9[18] = {-1, -1, 1, -1, 1, 1, -1, 1, 0, -1, 1, 0, 0, 1, -1, 0, 0, 0};
  const int nn = kernel_nnode(type);
  for (int a = 0; a < nn; a++) {
    xi[a] = type == ELEM_M3D3 ? t3[2 * a] : q9[2 * a];
    eta[a] = type == ELEM_M3D3 ? t3[2 * a + 1] : q9[2 * a + 1];
  }
}
/* A membrane in its local plane (size ~1), optionally distorted and curved (z bump), then
 * rotated by Q and shifted: Xl[3n] the local (unrotated) coordinates, X[3n] the placed ones. */
static __attribute__((unused)) void make_element(int type, real distort, real bump, const real Q[9], real *Xl, real *X)
{
  real xi[9], eta[9];
  node_params(type, xi, eta);
  const int nn = kernel_nnode(type);
  const real sc = type == ELEM_M3D3 ? 1.0 : 0.5;
  for (int a = 0; a < nn; a++) {
    real x = sc * xi[a] + distort * (0.3 * xi[a] * eta[a] + 0.1 * rnd());
    real y = sc * eta[a] + distort * (0.2 * xi[a] + 0.1 * rnd());
    Xl[3 * a] = x; Xl[3 * a + 1] = y; Xl[3 * a + 2] = bump * (x * x - 0.5 * y * y + 0.3 * x * y);
    matvec3(Q, Xl + 3 * a, X + 3 * a);
    X[3 * a] += 0.7; X[3 * a + 1] -= 1.3; X[3 * a + 2] += 2.1;
  }
}
/* u = Q (Fd - I) Xl + jitter * random */
static __attribute__((unused)) void deform(int nn, const real Fd[9], const real Q[9], const real *Xl, real jitter, real *u)
{
  for (int a = 0; a < nn; a++) {
    real d[3], w[3];
    matvec3(Fd, Xl + 3 * a, d);
    for (int i = 0; i < 3; i++) d[i] -= Xl[3 * a + i];
    matvec3(Q, d, w);
    for (int i = 0; i < 3; i++) u[3 * a + i] = w[i] + jitter * rnd();
  }
}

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
  cable_sec s = {2.068e8, 4.65e-5, 900, 1};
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

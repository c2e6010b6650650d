/* kernel_util.h: helpers shared by the kernel tests (t001-t010): EXPECT, a fixed-seed xorshift
 * rnd(), norms, rotations, and random membrane element set-up (make_element, deform). */
#ifndef PARASOL_KERNEL_UTIL_H
#define PARASOL_KERNEL_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "kernel.h"

static int nfail = 0;
#define EXPECT(cond, ...) do { if (!(cond)) { nfail++; printf("%s:%d: ", __FILE__, __LINE__); \
  printf(__VA_ARGS__); printf("\n"); } } while (0)

static unsigned long long rng_state = 88172645463325252ull;
static inline real rnd(void) /* uniform in [-1, 1) */
{
  rng_state ^= rng_state << 13; rng_state ^= rng_state >> 7; rng_state ^= rng_state << 17;
  return (real)(rng_state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}
static inline real norm(int n, const real *a)
{ real s = 0; for (int i = 0; i < n; i++) s += a[i] * a[i]; return sqrt(s); }
static inline real diffnorm(int n, const real *a, const real *b)
{ real s = 0; for (int i = 0; i < n; i++) s += (a[i] - b[i]) * (a[i] - b[i]); return sqrt(s); }

/* rotation matrix from an axis (normalized here) and an angle */
static inline void rotation(real ax, real ay, real az, real ang, real Q[9])
{
  const real l = sqrt(ax * ax + ay * ay + az * az); ax /= l; ay /= l; az /= l;
  const real c = cos(ang), s = sin(ang), C = 1 - c;
  const real q[9] = {c + ax * ax * C, ax * ay * C - az * s, ax * az * C + ay * s,
                     ay * ax * C + az * s, c + ay * ay * C, ay * az * C - ax * s,
                     az * ax * C - ay * s, az * ay * C + ax * s, c + az * az * C};
  memcpy(Q, q, sizeof q);
}
static inline void matvec3(const real Q[9], const real *v, real *w)
{ for (int i = 0; i < 3; i++) w[i] = Q[3 * i] * v[0] + Q[3 * i + 1] * v[1] + Q[3 * i + 2] * v[2]; }

/* the membrane types the kernel tests run over */
static const int memb_types[ELEM_NMEMB] = {ELEM_M3D3, ELEM_M3D4, ELEM_M3D9, ELEM_M3D6, ELEM_M3D8};
static inline int is_tri(int type) { return type == ELEM_M3D3 || type == ELEM_M3D6; }

/* parametric node positions of a membrane type (T3, T6: unit triangle, Q4/Q8/Q9: [-1,1]^2;
 * Abaqus order: corners, mid-sides, centre) */
static inline void node_params(int type, real *xi, real *eta)
{
  static const real t6[12] = {0, 0, 1, 0, 0, 1, 0.5, 0, 0.5, 0.5, 0, 0.5};
  static const real q9[18] = {-1, -1, 1, -1, 1, 1, -1, 1, 0, -1, 1, 0, 0, 1, -1, 0, 0, 0};
  const int nn = kernel_nnode(type);
  for (int a = 0; a < nn; a++) {
    xi[a] = is_tri(type) ? t6[2 * a] : q9[2 * a];
    eta[a] = is_tri(type) ? t6[2 * a + 1] : q9[2 * a + 1];
  }
}
/* A membrane in its local plane (size ~1), optionally distorted and curved (z bump), then
 * rotated by Q and shifted: Xl[3n] the local (unrotated) coordinates, X[3n] the placed ones. */
static inline void make_element(int type, real distort, real bump, const real Q[9], real *Xl, real *X)
{
  real xi[9], eta[9];
  node_params(type, xi, eta);
  const int nn = kernel_nnode(type);
  const real sc = is_tri(type) ? 1.0 : 0.5;
  for (int a = 0; a < nn; a++) {
    real x = sc * xi[a] + distort * (0.3 * xi[a] * eta[a] + 0.1 * rnd());
    real y = sc * eta[a] + distort * (0.2 * xi[a] + 0.1 * rnd());
    Xl[3 * a] = x; Xl[3 * a + 1] = y; Xl[3 * a + 2] = bump * (x * x - 0.5 * y * y + 0.3 * x * y);
    matvec3(Q, Xl + 3 * a, X + 3 * a);
    X[3 * a] += 0.7; X[3 * a + 1] -= 1.3; X[3 * a + 2] += 2.1;
  }
}
/* u = Q (Fd - I) Xl + jitter * random */
static inline void deform(int nn, const real Fd[9], const real Q[9], const real *Xl, real jitter, real *u)
{
  for (int a = 0; a < nn; a++) {
    real d[3], w[3];
    matvec3(Fd, Xl + 3 * a, d);
    for (int i = 0; i < 3; i++) d[i] -= Xl[3 * a + i];
    matvec3(Q, d, w);
    for (int i = 0; i < 3; i++) u[3 * a + i] = w[i] + jitter * rnd();
  }
}

#endif

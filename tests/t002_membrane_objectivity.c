/* t002_membrane_objectivity: rigid translation + large rotation of the current state rotates r
 * and K with it (r -> Q r, K -> Q K Q^T); rotating reference and state together does too; an
 * unstressed element moved rigidly has zero force (all membrane types, wrinkling on and off). */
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

static void rotate_vec(int nn, const real Q[9], const real *a, real *b)
{ for (int k = 0; k < nn; k++) matvec3(Q, a + 3 * k, b + 3 * k); }
/* B = Qb K Qb^T with Qb = blockdiag(Q) */
static void rotate_mat(int nn, const real Q[9], const real *K, real *B)
{
  const int nd = 3 * nn;
  for (int p = 0; p < nd; p++)
    for (int q = 0; q < nd; q++) {
      const int a = p / 3, i = p % 3, b = q / 3, j = q % 3;
      real v = 0;
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) v += Q[3 * i + k] * K[(3 * a + k) * nd + 3 * b + l] * Q[3 * j + l];
      B[p * nd + q] = v;
    }
}

int main(void)
{
  const int types[3] = {ELEM_M3D3, ELEM_M3D4, ELEM_M3D9};
  real Q0[9], R[9];
  rotation(0.2, 0.9, -0.4, 0.7, Q0);
  rotation(-1, 0.5, 2, 2.6, R); /* ~150 degrees */
  const real c[3] = {3.0, -7.0, 11.0};
  const real F[9] = {1.07, 0.05, 0, -0.02, 1.04, 0, 0, 0, 1};
  for (int w = 0; w < 2; w++)
    for (int it = 0; it < 3; it++) {
      const int type = types[it], nn = kernel_nnode(type), nd = 3 * nn;
      membrane_sec s = {2.0e8, 0.3, 3e-5, 900.0, w};
      real Xl[27], X[27], u[27], u2[27], x[27], r[27], K[729], r2[27], K2[729], rr[27], KR[729];
      make_element(type, 0.3, 0.2, Q0, Xl, X);
      const real fscale = s.E * s.t;
      /* unstressed rigid motion */
      for (int a = 0; a < nn; a++) {
        matvec3(R, X + 3 * a, x + 3 * a);
        for (int i = 0; i < 3; i++) u[3 * a + i] = x[3 * a + i] + c[i] - X[3 * a + i];
      }
      EXPECT(membrane_force_elem(type, X, u, &s, 0, r, K, NULL) == KERN_OK, "rc");
      EXPECT(norm(nd, r) < 1e-10 * fscale, "%s w=%d: rigid motion gives |r| = %.3e", kernel_name(type), w, norm(nd, r));
      /* stressed state, then rigid motion on top */
      deform(nn, F, Q0, Xl, 1e-3, u);
      membrane_force_elem(type, X, u, &s, 0, r, K, NULL);
      EXPECT(norm(nd, r) > 1e-3 * fscale, "%s: stressed force too small", kernel_name(type));
      for (int a = 0; a < nn; a++) {
        real xa[3] = {X[3 * a] + u[3 * a], X[3 * a + 1] + u[3 * a + 1], X[3 * a + 2] + u[3 * a + 2]};
        matvec3(R, xa, x + 3 * a);
        for (int i = 0; i < 3; i++) u2[3 * a + i] = x[3 * a + i] + c[i] - X[3 * a + i];
      }
      membrane_force_elem(type, X, u2, &s, 0, r2, K2, NULL);
      rotate_vec(nn, R, r, rr); rotate_mat(nn, R, K, KR);
      EXPECT(diffnorm(nd, r2, rr) < 1e-10 * norm(nd, r), "%s w=%d: r not objective: %.3e", kernel_name(type), w, diffnorm(nd, r2, rr) / norm(nd, r));
      EXPECT(diffnorm(nd * nd, K2, KR) < 1e-10 * norm(nd * nd, K), "%s w=%d: K not objective", kernel_name(type), w);
      /* rotate reference and displacement together: same element elsewhere in space */
      real X3[27], u3[27];
      rotate_vec(nn, R, X, X3); rotate_vec(nn, R, u, u3);
      membrane_force_elem(type, X3, u3, &s, 0, r2, K2, NULL);
      EXPECT(diffnorm(nd, r2, rr) < 1e-10 * norm(nd, r), "%s w=%d: r depends on the reference orientation", kernel_name(type), w);
      EXPECT(diffnorm(nd * nd, K2, KR) < 1e-10 * norm(nd * nd, K), "%s w=%d: K depends on the reference orientation", kernel_name(type), w);
      /* equilibrium of the element: sum of nodal forces and moments vanish */
      real sf[3] = {0, 0, 0}, sm[3] = {0, 0, 0};
      for (int a = 0; a < nn; a++) {
        const real *xa = x + 3 * a, *ra = rr + 3 * a; /* rotated state, rotated force */
        for (int i = 0; i < 3; i++) sf[i] += ra[i];
        sm[0] += xa[1] * ra[2] - xa[2] * ra[1]; sm[1] += xa[2] * ra[0] - xa[0] * ra[2]; sm[2] += xa[0] * ra[1] - xa[1] * ra[0];
      }
      EXPECT(norm(3, sf) < 1e-10 * norm(nd, r), "%s: net force %.3e", kernel_name(type), norm(3, sf));
      EXPECT(norm(3, sm) < 1e-10 * norm(nd, r) * 10, "%s: net moment %.3e", kernel_name(type), norm(3, sm));
    }
  return nfail ? 1 : 0;
}

/* t006_pressure_tangent: follower pressure load stiffness Kl = -df/du equals the central finite
 * difference of f on curved (non-flat), distorted, deformed T3/Q4/Q9 patches; Kl is not
 * symmetric; f is linear in p; the force on a flat element is -p A n (sign by node order). */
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

int main(void)
{
  const int types[3] = {ELEM_M3D3, ELEM_M3D4, ELEM_M3D9};
  real Q[9];
  rotation(0.4, 0.1, -0.7, 0.9, Q);
  const real F[9] = {1.1, 0.2, 0.05, -0.1, 0.95, 0.1, 0.02, 0.03, 1.0};
  for (int it = 0; it < 3; it++) {
    const int type = types[it], nn = kernel_nnode(type), nd = 3 * nn;
    real Xl[27], X[27], u[27], f[27], Kl[729], Kfd[729], fp[27], fm[27], up[27];
    make_element(type, 0.3, 0.4, Q, Xl, X);
    deform(nn, F, Q, Xl, 0.02, u);
    const real p = 23.94;
    EXPECT(pressure_force_elem(type, X, u, p, f, Kl) == KERN_OK, "rc");
    const real h = 1e-6;
    for (int q = 0; q < nd; q++) {
      memcpy(up, u, sizeof(real) * nd);
      up[q] = u[q] + h; pressure_force_elem(type, X, up, p, fp, NULL);
      up[q] = u[q] - h; pressure_force_elem(type, X, up, p, fm, NULL);
      for (int r = 0; r < nd; r++) Kfd[r * nd + q] = -(fp[r] - fm[r]) / (2 * h);
    }
    const real err = diffnorm(nd * nd, Kl, Kfd) / norm(nd * nd, Kl);
    EXPECT(err < 1e-6, "%s: |Kl - Kfd|/|Kl| = %.3e", kernel_name(type), err);
    real asym = 0;
    for (int a = 0; a < nd; a++) for (int b = 0; b < nd; b++) asym += fabs(Kl[a * nd + b] - Kl[b * nd + a]);
    EXPECT(asym > 1e-3 * norm(nd * nd, Kl), "%s: Kl unexpectedly symmetric", kernel_name(type));
    real f2[27];
    pressure_force_elem(type, X, u, 2 * p, f2, NULL);
    for (int i = 0; i < nd; i++) EXPECT(fabs(f2[i] - 2 * f[i]) < 1e-12 * norm(nd, f), "%s: f not linear in p", kernel_name(type));
    /* flat undeformed element in the xy plane: total force = -p A e_z */
    const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    make_element(type, 0.3, 0.0, I, Xl, X);
    memset(u, 0, sizeof u);
    pressure_force_elem(type, X, u, p, f, NULL);
    real tot[3] = {0, 0, 0};
    for (int a = 0; a < nn; a++) for (int i = 0; i < 3; i++) tot[i] += f[3 * a + i];
    const real A = membrane_area_elem(type, X);
    EXPECT(fabs(tot[0]) + fabs(tot[1]) < 1e-12 * p && fabs(tot[2] + p * A) < 1e-12 * p * A, "%s: total %.6g %.6g %.6g, want 0 0 %.6g", kernel_name(type), tot[0], tot[1], tot[2], -p * A);
  }
  return nfail ? 1 : 0;
}

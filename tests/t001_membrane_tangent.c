/* t001_membrane_tangent: membrane K = central finite difference of r (rel. error < 1e-6) for
 * M3D3/M3D4/M3D9 on curved, distorted, rotated elements, taut (with and without prestress and
 * wrinkling), wrinkled (uniaxial, pure shear), slack; each case checks the intended state. */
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

static const membrane_sec sec0 = {1000.0, 0.3, 0.01, 1.0, 0};

/* returns the relative error; asserts every Gauss point is in state want (-1: any) */
static real fd_check(int type, const real *X, const real *u, const membrane_sec *s, real sigma0,
                     int want, const char *what)
{
  const int nd = 3 * kernel_nnode(type), ng = kernel_ngauss(type);
  real r[27], K[729], Kfd[729], rp[27], rm[27], up[27];
  unsigned char ws[9];
  memset(ws, 255, sizeof ws);
  int rc = membrane_force_elem(type, X, u, s, sigma0, r, K, ws);
  EXPECT(rc == KERN_OK, "%s %s: rc %d", kernel_name(type), what, rc);
  if (want >= 0)
    for (int g = 0; g < ng; g++)
      EXPECT(ws[g] == want, "%s %s: gp %d state %d, want %d", kernel_name(type), what, g, ws[g], want);
  const real h = 1e-6;
  for (int q = 0; q < nd; q++) {
    memcpy(up, u, sizeof(real) * nd);
    up[q] = u[q] + h; membrane_force_elem(type, X, up, s, sigma0, rp, NULL, NULL);
    up[q] = u[q] - h; membrane_force_elem(type, X, up, s, sigma0, rm, NULL, NULL);
    for (int p = 0; p < nd; p++) Kfd[p * nd + q] = (rp[p] - rm[p]) / (2 * h);
  }
  const real err = diffnorm(nd * nd, K, Kfd) / norm(nd * nd, K);
  EXPECT(err < 1e-6, "%s %s: |K - Kfd|/|K| = %.3e", kernel_name(type), what, err);
  EXPECT(norm(nd, r) > 0 || want == WRINKLE_SLACK, "%s %s: zero force", kernel_name(type), what);
  /* symmetry of the membrane tangent */
  real asym = 0;
  for (int p = 0; p < nd; p++) for (int q = 0; q < nd; q++) asym += fabs(K[p * nd + q] - K[q * nd + p]);
  EXPECT(asym <= 1e-12 * norm(nd * nd, K) * nd, "%s %s: K not symmetric", kernel_name(type), what);
  return err;
}

int main(void)
{
  const int types[3] = {ELEM_M3D3, ELEM_M3D4, ELEM_M3D9};
  real Q[9];
  rotation(0.3, -0.5, 0.8, 2.1, Q);
  const real Ftaut[9] = {1.08, 0.04, 0, 0.02, 1.05, 0, 0, 0, 1};
  const real Funi[9] = {1.05, 0, 0, 0, 0.97, 0, 0, 0, 1};
  const real Fshear[9] = {1, 0.1, 0, 0, 1, 0, 0, 0, 1};
  const real Fshear2[9] = {1, 0.05, 0, 0.05, 1, 0, 0, 0, 1};
  const real Fslack[9] = {0.95, 0.01, 0, 0, 0.96, 0, 0, 0, 1};
  membrane_sec sw = sec0; sw.wrinkle = 1;
  for (int it = 0; it < 3; it++) {
    const int type = types[it], nn = kernel_nnode(type);
    real Xl[27], X[27], u[27];
    make_element(type, 0.3, 0.15, Q, Xl, X);
    deform(nn, Ftaut, Q, Xl, 1e-3, u);
    fd_check(type, X, u, &sec0, 0.0, -1, "taut, no wrinkling");
    fd_check(type, X, u, &sw, 0.0, WRINKLE_TAUT, "taut, wrinkling on");
    fd_check(type, X, u, &sec0, 5.0, -1, "taut, prestress");
    fd_check(type, X, u, &sw, 5.0, WRINKLE_TAUT, "taut, prestress, wrinkling on");
    deform(nn, Funi, Q, Xl, 1e-4, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_WRINKLED, "wrinkled uniaxial");
    fd_check(type, X, u, &sw, 2.0, WRINKLE_WRINKLED, "wrinkled uniaxial, prestress");
    fd_check(type, X, u, &sec0, 0.0, -1, "uniaxial stretch, no wrinkling");
    deform(nn, Fshear, Q, Xl, 1e-4, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_WRINKLED, "wrinkled simple shear");
    deform(nn, Fshear2, Q, Xl, 1e-4, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_WRINKLED, "wrinkled pure shear");
    deform(nn, Fslack, Q, Xl, 1e-4, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_SLACK, "slack");
    /* large rotation + stretch of the current state */
    real Q2[9], Fr[9];
    rotation(1, 1, 0.2, 1.2, Q2);
    for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) {
      Fr[3 * i + j] = 0; for (int k = 0; k < 3; k++) Fr[3 * i + j] += Q2[3 * i + k] * Ftaut[3 * k + j];
    }
    deform(nn, Fr, Q, Xl, 1e-3, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_TAUT, "taut, large rotation");
    for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) {
      Fr[3 * i + j] = 0; for (int k = 0; k < 3; k++) Fr[3 * i + j] += Q2[3 * i + k] * Funi[3 * k + j];
    }
    deform(nn, Fr, Q, Xl, 1e-4, u);
    fd_check(type, X, u, &sw, 0.0, WRINKLE_WRINKLED, "wrinkled, large rotation");
  }
  return nfail ? 1 : 0;
}

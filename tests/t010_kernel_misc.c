/* t010_kernel_misc: type table (names both ways, case-insensitive; node and Gauss counts),
 * shape tables = shape formulas at the Gauss points, partition of unity, KERN_INVERTED for
 * degenerate reference elements (collinear T3, collapsed Q4/Q9) and KERN_NONFINITE for
 * NaN/Inf in X or u, for force, stress and pressure kernels. */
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
  static const char *names[5] = {"M3D3", "M3D4", "M3D9", "T3D2", "MASS"};
  static const int nn[5] = {3, 4, 9, 2, 1}, ng[5] = {1, 4, 9, 0, 0};
  for (int t = 0; t < ELEM_NTYPES; t++) {
    EXPECT(strcmp(kernel_name(t), names[t]) == 0, "name %d", t);
    EXPECT(kernel_type_from_name(names[t]) == t, "from name %s", names[t]);
    EXPECT(kernel_nnode(t) == nn[t] && kernel_ngauss(t) == ng[t], "counts %d", t);
  }
  EXPECT(kernel_type_from_name("m3d4") == ELEM_M3D4 && kernel_type_from_name("t3D2") == ELEM_T3D2, "case-insensitive");
  EXPECT(kernel_type_from_name("M3D") == -1 && kernel_type_from_name("M3D44") == -1 && kernel_type_from_name("S4R") == -1, "unknown names");
  for (int t = ELEM_M3D3; t <= ELEM_M3D9; t++)
    for (int fm = 0; fm < 2; fm++) {
      const kernel_rule *R = kernel_rule_of(t, fm);
      real N[9], dx[9], de[9], wsum = 0;
      for (int g = 0; g < R->ng; g++) {
        kernel_shape_at(t, R->xi[g], R->eta[g], N, dx, de);
        real s = 0, sx = 0, se = 0;
        for (int a = 0; a < R->nn; a++) {
          EXPECT(fabs(N[a] - R->N[g * R->nn + a]) < 1e-15 && fabs(dx[a] - R->dNxi[g * R->nn + a]) < 1e-15 && fabs(de[a] - R->dNeta[g * R->nn + a]) < 1e-15, "%s table entry g %d a %d", kernel_name(t), g, a);
          s += N[a]; sx += dx[a]; se += de[a];
        }
        EXPECT(fabs(s - 1) < 1e-15 && fabs(sx) < 1e-15 && fabs(se) < 1e-15, "partition of unity");
        wsum += R->w[g];
      }
      EXPECT(fabs(wsum - (t == ELEM_M3D3 ? 0.5 : 4.0)) < 1e-14, "weights");
    }
  /* nodal interpolation: N_a(node b) = delta_ab */
  for (int t = ELEM_M3D3; t <= ELEM_M3D9; t++) {
    real xi[9], eta[9], N[9], dx[9], de[9];
    node_params(t, xi, eta);
    for (int b = 0; b < kernel_nnode(t); b++) {
      kernel_shape_at(t, xi[b], eta[b], N, dx, de);
      for (int a = 0; a < kernel_nnode(t); a++) EXPECT(fabs(N[a] - (a == b)) < 1e-15, "%s N_%d(node %d)", kernel_name(t), a, b);
    }
  }
  membrane_sec s = {1000, 0.3, 0.01, 1, 1};
  real u[27] = {0}, r[27], K[729], f[27], E[27];
  const real Xt[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  EXPECT(membrane_force_elem(ELEM_M3D3, Xt, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collinear T3");
  EXPECT(membrane_force_elem_ref(ELEM_M3D3, Xt, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collinear T3 ref");
  EXPECT(membrane_stress_elem(ELEM_M3D3, Xt, u, &s, 0, E, NULL, NULL, NULL) == KERN_INVERTED, "collinear T3 stress");
  EXPECT(pressure_force_elem(ELEM_M3D3, Xt, u, 1.0, f, K) == KERN_INVERTED, "collinear T3 pressure");
  EXPECT(membrane_area_elem(ELEM_M3D3, Xt) == 0, "collinear area");
  real Xq[27] = {0};
  for (int a = 0; a < 9; a++) Xq[3 * a] = a % 3; /* all nodes on a line */
  EXPECT(membrane_force_elem(ELEM_M3D4, Xq, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collapsed Q4");
  EXPECT(membrane_force_elem(ELEM_M3D9, Xq, u, &s, 0, r, NULL, NULL) == KERN_INVERTED, "collapsed Q9");
  EXPECT(membrane_force_elem(ELEM_T3D2, Xq, u, &s, 0, r, NULL, NULL) != KERN_OK, "non-membrane type accepted");
  const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  real Xl[27], X[27];
  for (int t = ELEM_M3D3; t <= ELEM_M3D9; t++) {
    make_element(t, 0.2, 0.1, I, Xl, X);
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_OK, "%s good element", kernel_name(t));
    u[4] = NAN;
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s NaN u", kernel_name(t));
    EXPECT(membrane_stress_elem(t, X, u, &s, 0, E, NULL, NULL, NULL) == KERN_NONFINITE, "%s NaN stress", kernel_name(t));
    EXPECT(pressure_force_elem(t, X, u, 1.0, f, NULL) == KERN_NONFINITE, "%s NaN pressure", kernel_name(t));
    u[4] = 0; X[5] = -INFINITY;
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s Inf X", kernel_name(t));
    EXPECT(membrane_force_elem_ref(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s Inf X ref", kernel_name(t));
    real m[9];
    EXPECT(mass_lumped_elem(t, X, 1, 1, m) == KERN_NONFINITE, "%s Inf mass", kernel_name(t));
  }
  return nfail ? 1 : 0;
}

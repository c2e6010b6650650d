/* t008_mass_loads: lumped (row-sum) and consistent masses carry the same total for every type,
 * equal to rho t A (membranes, curved ones against the area), rho A L (cable), m (MASS);
 * consistent matrices are symmetric with exact flat-element integrals (T3: A/12 (1 + delta));
 * lumped masses positive (Q9 corners 1/36 of the total); gravity sums to total mass * g;
 * drag f = -c L/2 (v - v_air) per node and Cd = -df/dv by finite difference. */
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
  rotation(1, 2, 3, 0.8, Q);
  const real rho = 94.25, t = 3.048e-4, g[3] = {0, 0, -9.81};
  for (int it = 0; it < 3; it++)
    for (int curved = 0; curved < 2; curved++) {
      const int type = types[it], nn = kernel_nnode(type);
      real Xl[27], X[27], m[9], mc[81], f[27];
      make_element(type, curved ? 0.3 : 0.0, curved ? 0.3 : 0.0, Q, Xl, X);
      EXPECT(mass_lumped_elem(type, X, rho, t, m) == KERN_OK && mass_consistent_elem(type, X, rho, t, mc) == KERN_OK, "rc");
      real tl = 0, tc = 0, asym = 0;
      for (int a = 0; a < nn; a++) {
        tl += m[a];
        EXPECT(m[a] > 0, "%s: lumped mass %d not positive", kernel_name(type), a);
        for (int b = 0; b < nn; b++) { tc += mc[a * nn + b]; asym += fabs(mc[a * nn + b] - mc[b * nn + a]); }
      }
      const real want = rho * t * membrane_area_elem(type, X);
      EXPECT(fabs(tl - want) < 1e-13 * want && fabs(tc - want) < 1e-13 * want, "%s: totals %.15g %.15g, want %.15g", kernel_name(type), tl, tc, want);
      EXPECT(asym == 0, "%s: consistent mass not symmetric", kernel_name(type));
      if (!curved) {
        const real A = membrane_area_elem(type, X), mt = rho * t * A;
        if (type == ELEM_M3D3) {
          for (int a = 0; a < 3; a++) for (int b = 0; b < 3; b++)
            EXPECT(fabs(mc[3 * a + b] - mt / 12 * (a == b ? 2 : 1)) < 1e-14 * mt, "T3 consistent mass entry %d %d", a, b);
          EXPECT(fabs(A - 0.5) < 1e-15, "T3 area");
        }
        if (type == ELEM_M3D4) for (int a = 0; a < 4; a++) EXPECT(fabs(m[a] - mt / 4) < 1e-14 * mt, "Q4 lumped %d", a);
        if (type == ELEM_M3D9) {
          EXPECT(fabs(m[0] - mt / 36) < 1e-14 * mt && fabs(m[4] - mt / 9) < 1e-14 * mt && fabs(m[8] - 4 * mt / 9) < 1e-14 * mt, "Q9 lumped pattern");
          EXPECT(fabs(mc[0] - 16 * mt / 900) < 1e-14 * mt, "Q9 consistent corner %.15g", mc[0] / mt);
        }
      }
      gravity_force_elem(nn, m, g, f);
      real fz = 0, fxy = 0;
      for (int a = 0; a < nn; a++) { fz += f[3 * a + 2]; fxy += fabs(f[3 * a]) + fabs(f[3 * a + 1]); }
      EXPECT(fabs(fz - tl * g[2]) < 1e-13 * tl * 9.81 && fxy == 0, "%s: gravity sum", kernel_name(type));
    }
  /* cable */
  const real Xc[6] = {0, 0, 0, 3, 4, 12}; /* L = 13 */
  real m[2], mc[4];
  mass_lumped_elem(ELEM_T3D2, Xc, 900, 2e-3, m); mass_consistent_elem(ELEM_T3D2, Xc, 900, 2e-3, mc);
  const real mt = 900 * 2e-3 * 13;
  EXPECT(fabs(m[0] + m[1] - mt) < 1e-12 && fabs(mc[0] + mc[1] + mc[2] + mc[3] - mt) < 1e-12 && fabs(mc[1] - mt / 6) < 1e-12, "cable mass");
  /* payload */
  real mp, mpc;
  EXPECT(mass_lumped_elem(ELEM_MASS, Xc, 0, 9785.6, &mp) == KERN_OK && mp == 9785.6, "payload lumped %g", mp);
  EXPECT(mass_consistent_elem(ELEM_MASS, Xc, 0, 9785.6, &mpc) == KERN_OK && mpc == 9785.6, "payload consistent");
  real fpay[3];
  gravity_force_elem(1, &mp, g, fpay);
  EXPECT(fpay[2] == 9785.6 * -9.81 && fpay[0] == 0, "payload gravity");
  /* drag */
  const real v[6] = {1, -2, 0.5, 3, 1, -1}, vair[3] = {0.5, 0.5, 2}, c = 0.7;
  real f[6], Cd[36], fp[6], fm[6], vp[6], Cfd[36];
  EXPECT(drag_force_elem(Xc, v, c, vair, f, Cd) == KERN_OK, "drag rc");
  for (int a = 0; a < 2; a++) for (int i = 0; i < 3; i++)
    EXPECT(fabs(f[3 * a + i] + c * 6.5 * (v[3 * a + i] - vair[i])) < 1e-12, "drag value %d %d", a, i);
  const real h = 1e-6;
  for (int q = 0; q < 6; q++) {
    memcpy(vp, v, sizeof vp); vp[q] += h; drag_force_elem(Xc, vp, c, vair, fp, NULL);
    vp[q] = v[q] - h; drag_force_elem(Xc, vp, c, vair, fm, NULL);
    for (int p = 0; p < 6; p++) Cfd[6 * p + q] = -(fp[p] - fm[p]) / (2 * h);
  }
  EXPECT(diffnorm(36, Cd, Cfd) < 1e-6 * norm(36, Cd), "drag Cd vs FD");
  const real vnan[6] = {0, NAN, 0, 0, 0, 0};
  EXPECT(drag_force_elem(Xc, vnan, c, vair, f, Cd) == KERN_NONFINITE, "drag NaN");
  return nfail ? 1 : 0;
}

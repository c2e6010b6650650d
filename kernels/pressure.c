/* pressure.c: follower pressure on membranes, integrated over the current surface.
 *   f_a  = -p sum_g w N_a (x,xi x x,eta)          (positive p acts against the node-order normal)
 *   Kl_ab = -df_a/du_b = p sum_g w N_a (dN_b/deta [x,xi]x - dN_b/dxi [x,eta]x)
 * with [v]x the cross-product matrix ([v]x w = v x w). Not symmetric. Gauss rules as for the
 * stiffness: exact for the polynomial integrands of flat T3 (1 pt), Q4 (2x2), Q8 and Q9 (3x3) and
 * straight-sided T6 (6 points, degree 4).
 * The element's share of the volume a closed surface encloses, on the same rules:
 *   V_e = -(1/3) sum_g w (x - c).(x,xi x x,eta)
 * so that the pressure's virtual work is p dV (the sign of f above). The integrand is
 * polynomial: degree 1 on a flat T3 (1 point), 2 per direction on Q4 (2x2), 5 per direction
 * on Q8 and Q9 (3x3), 4 on T6 (6 points, degree 4, curved sides too): every rule is exact. */
#include "kernel.h"

#include <math.h>

/* The kernel; nn and check compile-time constants in the callers below. check = 0: the
 * caller knows the reference is not degenerate (membrane_geom_elem said so), and the
 * reference tangents are not formed at all. */
static inline __attribute__((always_inline)) int
pressure_core(const int nn, const int check, const kernel_rule *rule, const real *X, const real *u, real p,
              real *f, real *Kl)
{
  const int nd = 3 * nn;
  real x[3 * KERN_MAX_NODES], z = p * 0;
  for (int i = 0; i < nd; i++) { z += X[i] * 0 + u[i] * 0; x[i] = X[i] + u[i]; f[i] = 0; }
  if (z != 0) return KERN_NONFINITE;
  if (Kl) for (int i = 0; i < nd * nd; i++) Kl[i] = 0;
  for (int g = 0; g < rule->ng; g++) {
    const real *N = rule->N + g * nn, *dx = rule->dNxi + g * nn, *de = rule->dNeta + g * nn;
    real a1[3] = {0, 0, 0}, a2[3] = {0, 0, 0};
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) { a1[i] += dx[a] * x[3 * a + i]; a2[i] += de[a] * x[3 * a + i]; }
    if (check) {
      real G1[3] = {0, 0, 0}, G2[3] = {0, 0, 0};
      for (int a = 0; a < nn; a++)
        for (int i = 0; i < 3; i++) { G1[i] += dx[a] * X[3 * a + i]; G2[i] += de[a] * X[3 * a + i]; }
      const real R0 = G1[1] * G2[2] - G1[2] * G2[1], R1 = G1[2] * G2[0] - G1[0] * G2[2],
                 R2 = G1[0] * G2[1] - G1[1] * G2[0];
      if (!(R0 * R0 + R1 * R1 + R2 * R2 > 0)) return KERN_INVERTED;
    }
    const real n[3] = {a1[1] * a2[2] - a1[2] * a2[1], a1[2] * a2[0] - a1[0] * a2[2],
                       a1[0] * a2[1] - a1[1] * a2[0]};
    const real pw = p * rule->w[g];
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) f[3 * a + i] -= pw * N[a] * n[i];
    if (!Kl) continue;
    for (int b = 0; b < nn; b++) {
      /* M = de_b [a1]x - dx_b [a2]x, a skew matrix with axial vector v */
      const real v0 = de[b] * a1[0] - dx[b] * a2[0], v1 = de[b] * a1[1] - dx[b] * a2[1],
                 v2 = de[b] * a1[2] - dx[b] * a2[2];
      for (int a = 0; a < nn; a++) {
        const real c = pw * N[a];
        real *Kab = Kl + (3 * a) * nd + 3 * b;
        Kab[1] -= c * v2;          Kab[2] += c * v1;
        Kab[nd] += c * v2;         Kab[nd + 2] -= c * v0;
        Kab[2 * nd] -= c * v1;     Kab[2 * nd + 1] += c * v0;
      }
    }
  }
  return KERN_OK;
}

int pressure_force_elem(int type, const real *X, const real *u, real p, real *f, real *Kl)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (!rule) return KERN_INVERTED;
  return pressure_core(rule->nn, 1, rule, X, u, p, f, Kl);
}

/* specialized per node count (the loops unroll; AVX2 clones, kernel.h: same bits) */
PS_CLONES static int pressure_t3(const real *X, const real *u, real p, real *f, real *Kl)
{ return pressure_core(3, 0, kernel_rule_of(ELEM_M3D3, 0), X, u, p, f, Kl); }
PS_CLONES static int pressure_q4(const real *X, const real *u, real p, real *f, real *Kl)
{ return pressure_core(4, 0, kernel_rule_of(ELEM_M3D4, 0), X, u, p, f, Kl); }
PS_CLONES static int pressure_q9(const real *X, const real *u, real p, real *f, real *Kl)
{ return pressure_core(9, 0, kernel_rule_of(ELEM_M3D9, 0), X, u, p, f, Kl); }
PS_CLONES static int pressure_t6(const real *X, const real *u, real p, real *f, real *Kl)
{ return pressure_core(6, 0, kernel_rule_of(ELEM_M3D6, 0), X, u, p, f, Kl); }
PS_CLONES static int pressure_q8(const real *X, const real *u, real p, real *f, real *Kl)
{ return pressure_core(8, 0, kernel_rule_of(ELEM_M3D8, 0), X, u, p, f, Kl); }

int pressure_force_elem_valid(int type, const real *X, const real *u, real p, real *f, real *Kl)
{
  switch (type) {
  case ELEM_M3D3: return pressure_t3(X, u, p, f, Kl);
  case ELEM_M3D4: return pressure_q4(X, u, p, f, Kl);
  case ELEM_M3D9: return pressure_q9(X, u, p, f, Kl);
  case ELEM_M3D6: return pressure_t6(X, u, p, f, Kl);
  case ELEM_M3D8: return pressure_q8(X, u, p, f, Kl);
  default: return KERN_INVERTED;
  }
}

real pressure_volume_elem(int type, const real *X, const real *u, const real c[3], real *area)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (area) *area = 0;
  if (!rule) return 0;
  const int nn = rule->nn;
  real x[3 * KERN_MAX_NODES], V = 0, A = 0;
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) x[3 * a + i] = X[3 * a + i] + (u ? u[3 * a + i] : 0) - c[i];
  for (int g = 0; g < rule->ng; g++) {
    const real *N = rule->N + g * nn, *dx = rule->dNxi + g * nn, *de = rule->dNeta + g * nn;
    real xg[3] = {0, 0, 0}, a1[3] = {0, 0, 0}, a2[3] = {0, 0, 0};
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) {
        xg[i] += N[a] * x[3 * a + i]; a1[i] += dx[a] * x[3 * a + i]; a2[i] += de[a] * x[3 * a + i];
      }
    const real n[3] = {a1[1] * a2[2] - a1[2] * a2[1], a1[2] * a2[0] - a1[0] * a2[2], a1[0] * a2[1] - a1[1] * a2[0]};
    V += rule->w[g] * (xg[0] * n[0] + xg[1] * n[1] + xg[2] * n[2]);
    A += rule->w[g] * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  if (area) *area = A;
  return -V / 3;
}

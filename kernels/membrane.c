/* membrane.c: total Lagrangian SVK plane-stress membranes M3D3, M3D4, M3D6, M3D8, M3D9 (force, tangent,
 * Gauss-point strain/stress, reference area), and the straightforward _ref twin.
 *
 * At each Gauss point, from the reference tangents G1 = X,xi and G2 = X,eta:
 *   e1 = G1/|G1|, e2 = n x e1 (n the unit normal),  J = [[|G1|, G2.e1], [0, |G1xG2|/|G1|]]
 *   B_a = (dN_a/ds1, dN_a/ds2) = (dN_a/dxi, dN_a/deta) J^-1,   F_alpha = sum_a B_a,alpha x_a
 *   E = (F_alpha . F_beta - delta)/2,  S from wrinkle_stress_point,  dA = |G1 x G2| w
 *   r_a  = t dA sum S_ab B_a,b F_a
 *   K_ab = t dA [ Ba^T Dt Bb + (B_a . S B_b) I ]   (material + geometric; symmetric)
 * with Ba the 3x3 strain-displacement block (rows E11, E22, 2E12; columns x, y, z). */
#include <math.h>
#include <string.h>
#include "kernel.h"

/* relative threshold on |G1 x G2| / (|G1| |G2|) below which the reference is degenerate */
#define MEMB_DEGEN 1e-12

static inline int all_finite(int n, const real *X, const real *u)
{
  real z = 0;
  for (int i = 0; i < n; i++) z += X[i] * 0 + u[i] * 0; /* NaN iff some value is NaN/Inf */
  return z == 0;
}

/* Reference frame at one Gauss point: B1[a], B2[a] local derivatives, returns detJ (<= 0 when
 * degenerate). */
static inline __attribute__((always_inline)) real
frame_point(int nn, const real *X, const real *dx, const real *de, real *B1, real *B2)
{
  real g1[3] = {0, 0, 0}, g2[3] = {0, 0, 0};
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) { g1[i] += dx[a] * X[3 * a + i]; g2[i] += de[a] * X[3 * a + i]; }
  const real nx = g1[1] * g2[2] - g1[2] * g2[1];
  const real ny = g1[2] * g2[0] - g1[0] * g2[2];
  const real nz = g1[0] * g2[1] - g1[1] * g2[0];
  const real n2 = nx * nx + ny * ny + nz * nz;
  const real g11 = g1[0] * g1[0] + g1[1] * g1[1] + g1[2] * g1[2];
  const real g22 = g2[0] * g2[0] + g2[1] * g2[1] + g2[2] * g2[2];
  if (!(n2 > MEMB_DEGEN * MEMB_DEGEN * g11 * g22)) return 0;
  const real detJ = sqrt(n2), lg1 = sqrt(g11);
  const real i11 = 1 / lg1;                                   /* 1/j11 */
  const real j12 = (g1[0] * g2[0] + g1[1] * g2[1] + g1[2] * g2[2]) * i11;
  const real i22 = lg1 / detJ;                                /* 1/j22 */
  const real i12 = -j12 * i11 * i22;
  for (int a = 0; a < nn; a++) { B1[a] = dx[a] * i11; B2[a] = dx[a] * i12 + de[a] * i22; }
  return detJ;
}

/* R_alpha = dX/ds_alpha (the orthonormal reference frame vectors) from B1, B2 */
static inline __attribute__((always_inline)) void
frame_vectors(const int nn, const real *B1, const real *B2, const real *X, real R1[3], real R2[3])
{
  for (int i = 0; i < 3; i++) { R1[i] = 0; R2[i] = 0; }
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) { R1[i] += B1[a] * X[3 * a + i]; R2[i] += B2[a] * X[3 * a + i]; }
}

/* Green-Lagrange strain (E11, E22, 2 E12) at a point from the frame derivatives B1, B2 and
 * frame vectors R1, R2: F_alpha = R_alpha + H_alpha with H = du/ds, E = (R.H + H.R + H.H)/2.
 * Computing |F|^2 - 1 instead would cancel ~16 digits against 1 and floor Newton's residual
 * near 1e-10 on small strains. F1, F2 out. */
static inline __attribute__((always_inline)) void
strain_from_frame(const int nn, const real *B1, const real *B2, const real *R1, const real *R2,
                  const real *u, real F1[3], real F2[3], real Ev[3])
{
  real H1[3] = {0, 0, 0}, H2[3] = {0, 0, 0};
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) { H1[i] += B1[a] * u[3 * a + i]; H2[i] += B2[a] * u[3 * a + i]; }
  for (int i = 0; i < 3; i++) { F1[i] = R1[i] + H1[i]; F2[i] = R2[i] + H2[i]; }
  Ev[0] = R1[0] * H1[0] + R1[1] * H1[1] + R1[2] * H1[2] + 0.5 * (H1[0] * H1[0] + H1[1] * H1[1] + H1[2] * H1[2]);
  Ev[1] = R2[0] * H2[0] + R2[1] * H2[1] + R2[2] * H2[2] + 0.5 * (H2[0] * H2[0] + H2[1] * H2[1] + H2[2] * H2[2]);
  Ev[2] = R1[0] * H2[0] + R1[1] * H2[1] + R1[2] * H2[2] + H1[0] * R2[0] + H1[1] * R2[1] + H1[2] * R2[2] +
          H1[0] * H2[0] + H1[1] * H2[1] + H1[2] * H2[2];
}

static inline __attribute__((always_inline)) void
strain_from_gradients(const int nn, const real *B1, const real *B2, const real *X, const real *u,
                      real F1[3], real F2[3], real Ev[3])
{
  real R1[3], R2[3];
  frame_vectors(nn, B1, B2, X, R1, R2);
  strain_from_frame(nn, B1, B2, R1, R2, u, F1, F2, Ev);
}

/* The reference geometry of one element (membrane_geom_elem): per Gauss point g, at
 * geo + g (2 nn + 7): B1[nn], B2[nn], R1[3], R2[3], detJ (0: degenerate) */
static inline __attribute__((always_inline)) int
geom_core(const int nn, const kernel_rule *rule, const real *X, real *geo)
{
  int st = KERN_OK;
  for (int g = 0; g < rule->ng; g++) {
    real *p = geo + (size_t)g * (2 * nn + 7);
    const real detJ = frame_point(nn, X, rule->dNxi + g * nn, rule->dNeta + g * nn, p, p + nn);
    frame_vectors(nn, p, p + nn, X, p + 2 * nn, p + 2 * nn + 3);
    p[2 * nn + 6] = detJ;
    if (detJ == 0) st = KERN_INVERTED;
  }
  return st;
}

/* The damping stress at one Gauss point (membrane_force_elem_rate): dE/dt = (F1.V1, F2.V2,
 * F1.V2 + F2.V1) with V_alpha = dv/ds_alpha, S += beta D_el dE/dt, D += cv beta D_el. */
static inline __attribute__((always_inline)) void
damping_point(const int nn, const real *B1, const real *B2, const real F1[3], const real F2[3],
              const kern_rate *rt, const membrane_sec *s, real S[3], real *D)
{
  real V1[3] = {0, 0, 0}, V2[3] = {0, 0, 0};
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) { V1[i] += B1[a] * rt->v[3 * a + i]; V2[i] += B2[a] * rt->v[3 * a + i]; }
  const real d0 = F1[0] * V1[0] + F1[1] * V1[1] + F1[2] * V1[2];
  const real d1 = F2[0] * V2[0] + F2[1] * V2[1] + F2[2] * V2[2];
  const real d2 = F1[0] * V2[0] + F1[1] * V2[1] + F1[2] * V2[2] + F2[0] * V1[0] + F2[1] * V1[1] + F2[2] * V1[2];
  const real c = s->beta * s->E / (1 - s->nu * s->nu), cs = s->nu * c, cg = 0.5 * (1 - s->nu) * c;
  S[0] += c * d0 + cs * d1;
  S[1] += cs * d0 + c * d1;
  S[2] += cg * d2;
  if (D) {
    D[0] += rt->cv * c;  D[1] += rt->cv * cs;
    D[3] += rt->cv * cs; D[4] += rt->cv * c;
    D[8] += rt->cv * cg;
  }
}

/* The optimized force/tangent, specialized by the compiler for each (nn, ng). */
static inline __attribute__((always_inline)) int
membrane_core(const int nn, const kernel_rule *rule, const real *geo, const real *u, const kern_rate *rt,
              const membrane_sec *s, real sigma0, real *r, real *K, unsigned char *wstate)
{
  const int nd = 3 * nn, ng = rule->ng;
  if (!all_finite(nd, u, u)) return KERN_NONFINITE;
  for (int i = 0; i < nd; i++) r[i] = 0;
  if (K) memset(K, 0, sizeof(real) * nd * nd);
  for (int g = 0; g < ng; g++) {
    const real *pg = geo + (size_t)g * (2 * nn + 7);
    const real *B1 = pg, *B2 = pg + nn, detJ = pg[2 * nn + 6];
    if (detJ == 0) return KERN_INVERTED;
    real F1[3], F2[3], Ev[3];
    strain_from_frame(nn, B1, B2, pg + 2 * nn, pg + 2 * nn + 3, u, F1, F2, Ev);
    real S[3], D[9];
    const int st = wrinkle_stress_point(Ev, s->E, s->nu, sigma0, s->wrinkle, S, K ? D : NULL);
    if (wstate && s->wrinkle) wstate[g] = (unsigned char)st;
    if (rt) damping_point(nn, B1, B2, F1, F2, rt, s, S, K ? D : NULL);
    const real wt = s->t * detJ * rule->w[g];
    const real s11 = wt * S[0], s22 = wt * S[1], s12 = wt * S[2];
    /* P_alpha = sum_beta S_alpha,beta F_beta: r_a = B1[a] P1 + B2[a] P2 */
    real P1[3], P2[3];
    for (int i = 0; i < 3; i++) { P1[i] = s11 * F1[i] + s12 * F2[i]; P2[i] = s12 * F1[i] + s22 * F2[i]; }
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) r[3 * a + i] += B1[a] * P1[i] + B2[a] * P2[i];
    if (!K) continue;
    for (int k = 0; k < 9; k++) D[k] *= wt;
    /* Per node b: DB_b = D Bb (3x3), Bb rows: B1 F1, B2 F2, B1 F2 + B2 F1. With
     * D F-products precomputed (DF1_k = D_k0 F1 + D_k2 F2, DF2_k = D_k1 F2 + D_k2 F1),
     * DB_b[k] = B1[b] DF1_k + B2[b] DF2_k. */
    real DF1[3][3], DF2[3][3];
    for (int k = 0; k < 3; k++)
      for (int j = 0; j < 3; j++) {
        DF1[k][j] = D[3 * k] * F1[j] + D[3 * k + 2] * F2[j];
        DF2[k][j] = D[3 * k + 1] * F2[j] + D[3 * k + 2] * F1[j];
      }
    /* Ba^T DB_b = (B1[a] F1 ⊗ DB_b[0] + B2[a] F2 ⊗ DB_b[1] + (B1[a] F2 + B2[a] F1) ⊗ DB_b[2]);
     * regroup: = B1[a] (F1 ⊗ DB0 + F2 ⊗ DB2) + B2[a] (F2 ⊗ DB1 + F1 ⊗ DB2) */
    for (int b = 0; b < nn; b++) {
      real DB[3][3];
      for (int k = 0; k < 3; k++)
        for (int j = 0; j < 3; j++) DB[k][j] = B1[b] * DF1[k][j] + B2[b] * DF2[k][j];
      real H1[3][3], H2[3][3]; /* H1 = F1⊗DB0 + F2⊗DB2, H2 = F2⊗DB1 + F1⊗DB2 */
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          H1[i][j] = F1[i] * DB[0][j] + F2[i] * DB[2][j];
          H2[i][j] = F2[i] * DB[1][j] + F1[i] * DB[2][j];
        }
      const real q1 = s11 * B1[b] + s12 * B2[b], q2 = s12 * B1[b] + s22 * B2[b];
      for (int a = 0; a <= b; a++) {
        const real geo = B1[a] * q1 + B2[a] * q2;
        real *Kab = K + (3 * a) * nd + 3 * b;
        for (int i = 0; i < 3; i++) {
          for (int j = 0; j < 3; j++) Kab[i * nd + j] += B1[a] * H1[i][j] + B2[a] * H2[i][j];
          Kab[i * nd + i] += geo;
        }
      }
    }
  }
  if (K) /* mirror the upper blocks: K_ba = K_ab^T */
    for (int b = 0; b < nn; b++)
      for (int a = 0; a < b; a++)
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++)
            K[(3 * b + j) * nd + 3 * a + i] = K[(3 * a + i) * nd + 3 * b + j];
  return KERN_OK;
}

/* AVX2 clones (kernel.h): M3D4 2106 -> 1860 ns, M3D9 12800 -> 11870 ns per element pass
 * with matrices (parasol calibrate) */
PS_CLONES static int membrane_t3(const real *geo, const real *u, const kern_rate *rt, const membrane_sec *s,
                       real sigma0, real *r, real *K, unsigned char *w)
{ return membrane_core(3, kernel_rule_of(ELEM_M3D3, 0), geo, u, rt, s, sigma0, r, K, w); }
PS_CLONES static int membrane_q4(const real *geo, const real *u, const kern_rate *rt, const membrane_sec *s,
                       real sigma0, real *r, real *K, unsigned char *w)
{ return membrane_core(4, kernel_rule_of(ELEM_M3D4, 0), geo, u, rt, s, sigma0, r, K, w); }
PS_CLONES static int membrane_q9(const real *geo, const real *u, const kern_rate *rt, const membrane_sec *s,
                       real sigma0, real *r, real *K, unsigned char *w)
{ return membrane_core(9, kernel_rule_of(ELEM_M3D9, 0), geo, u, rt, s, sigma0, r, K, w); }
PS_CLONES static int membrane_t6(const real *geo, const real *u, const kern_rate *rt, const membrane_sec *s,
                       real sigma0, real *r, real *K, unsigned char *w)
{ return membrane_core(6, kernel_rule_of(ELEM_M3D6, 0), geo, u, rt, s, sigma0, r, K, w); }
PS_CLONES static int membrane_q8(const real *geo, const real *u, const kern_rate *rt, const membrane_sec *s,
                       real sigma0, real *r, real *K, unsigned char *w)
{ return membrane_core(8, kernel_rule_of(ELEM_M3D8, 0), geo, u, rt, s, sigma0, r, K, w); }

int membrane_geom_size(int type)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  return rule ? rule->ng * (2 * rule->nn + 7) : 0;
}

int membrane_geom_elem(int type, const real *X, real *geo)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (!rule) return KERN_INVERTED;
  if (!all_finite(3 * rule->nn, X, X)) return KERN_NONFINITE;
  switch (type) {
  case ELEM_M3D3: return geom_core(3, rule, X, geo);
  case ELEM_M3D4: return geom_core(4, rule, X, geo);
  case ELEM_M3D6: return geom_core(6, rule, X, geo);
  case ELEM_M3D8: return geom_core(8, rule, X, geo);
  default: return geom_core(9, rule, X, geo);
  }
}

int membrane_force_elem_rate(int type, const real *geo, const real *u, const kern_rate *rt,
                             const membrane_sec *s, real sigma0, real *r, real *K, unsigned char *wstate)
{
  if (rt && !(s->beta > 0)) rt = NULL;
  if (rt && !all_finite(3 * kernel_nnode(type), rt->v, rt->v)) return KERN_NONFINITE;
  switch (type) {
  case ELEM_M3D3: return membrane_t3(geo, u, rt, s, sigma0, r, K, wstate);
  case ELEM_M3D4: return membrane_q4(geo, u, rt, s, sigma0, r, K, wstate);
  case ELEM_M3D9: return membrane_q9(geo, u, rt, s, sigma0, r, K, wstate);
  case ELEM_M3D6: return membrane_t6(geo, u, rt, s, sigma0, r, K, wstate);
  case ELEM_M3D8: return membrane_q8(geo, u, rt, s, sigma0, r, K, wstate);
  default: return KERN_INVERTED;
  }
}

int membrane_force_elem_geo(int type, const real *geo, const real *u, const membrane_sec *s,
                            real sigma0, real *r, real *K, unsigned char *wstate)
{
  return membrane_force_elem_rate(type, geo, u, NULL, s, sigma0, r, K, wstate);
}

int membrane_force_elem(int type, const real *X, const real *u, const membrane_sec *s,
                        real sigma0, real *r, real *K, unsigned char *wstate)
{
  real geo[KERN_MAX_GP * (2 * KERN_MAX_NODES + 7)];
  if (membrane_geom_elem(type, X, geo) == KERN_NONFINITE) return KERN_NONFINITE;
  /* an inverted reference (detJ 0 in geo) or a type that is not a membrane: the evaluation
   * says so, after the NaN check on u, as before */
  return membrane_force_elem_geo(type, geo, u, s, sigma0, r, K, wstate);
}

int membrane_stress_elem(int type, const real *X, const real *u, const membrane_sec *s,
                         real sigma0, real *Eg, real *Sg, real *principal,
                         unsigned char *wstate)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (!rule) return KERN_INVERTED;
  const int nn = rule->nn, nd = 3 * nn;
  if (!all_finite(nd, X, u)) return KERN_NONFINITE;
  for (int g = 0; g < rule->ng; g++) {
    real B1[KERN_MAX_NODES], B2[KERN_MAX_NODES];
    if (frame_point(nn, X, rule->dNxi + g * nn, rule->dNeta + g * nn, B1, B2) == 0)
      return KERN_INVERTED;
    real F1[3], F2[3], Ev[3];
    strain_from_gradients(nn, B1, B2, X, u, F1, F2, Ev);
    real S[3];
    const int st = wrinkle_stress_point(Ev, s->E, s->nu, sigma0, s->wrinkle, S, NULL);
    if (wstate && s->wrinkle) wstate[g] = (unsigned char)st;
    if (Eg) { Eg[3 * g] = Ev[0]; Eg[3 * g + 1] = Ev[1]; Eg[3 * g + 2] = 0.5 * Ev[2]; }
    if (Sg) for (int k = 0; k < 3; k++) Sg[3 * g + k] = S[k];
    if (principal) {
      const real m = 0.5 * (S[0] + S[1]), d = 0.5 * (S[0] - S[1]);
      const real R = sqrt(d * d + S[2] * S[2]);
      principal[2 * g] = m + R; principal[2 * g + 1] = m - R;
    }
  }
  return KERN_OK;
}

real membrane_area_elem(int type, const real *X)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (!rule) return 0;
  real A = 0;
  for (int g = 0; g < rule->ng; g++) {
    real B1[KERN_MAX_NODES], B2[KERN_MAX_NODES];
    A += rule->w[g] * frame_point(rule->nn, X, rule->dNxi + g * rule->nn,
                                  rule->dNeta + g * rule->nn, B1, B2);
  }
  return A;
}

/* ---- _ref twin: explicit frame vectors, explicit B (3 x 3n), K = B^T D B + G ---- */
static void cross3(const real *a, const real *b, real *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1]; c[1] = a[2] * b[0] - a[0] * b[2]; c[2] = a[0] * b[1] - a[1] * b[0];
}
static real dot3(const real *a, const real *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

int membrane_force_elem_ref(int type, const real *X, const real *u, const membrane_sec *s,
                            real sigma0, real *r, real *K, unsigned char *wstate)
{
  const kernel_rule *rule = kernel_rule_of(type, 0);
  if (!rule) return KERN_INVERTED;
  const int nn = rule->nn, nd = 3 * nn;
  for (int i = 0; i < nd; i++)
    if (!isfinite(X[i]) || !isfinite(u[i])) return KERN_NONFINITE;
  for (int i = 0; i < nd; i++) r[i] = 0;
  if (K) for (int i = 0; i < nd * nd; i++) K[i] = 0;
  for (int g = 0; g < rule->ng; g++) {
    real N[KERN_MAX_NODES], dx[KERN_MAX_NODES], de[KERN_MAX_NODES];
    kernel_shape_at(type, rule->xi[g], rule->eta[g], N, dx, de);
    real G1[3] = {0, 0, 0}, G2[3] = {0, 0, 0};
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) { G1[i] += dx[a] * X[3 * a + i]; G2[i] += de[a] * X[3 * a + i]; }
    real nv[3], e1[3], e2[3];
    cross3(G1, G2, nv);
    const real detJ = sqrt(dot3(nv, nv));
    if (!(detJ > MEMB_DEGEN * sqrt(dot3(G1, G1) * dot3(G2, G2)))) return KERN_INVERTED;
    for (int i = 0; i < 3; i++) { nv[i] /= detJ; e1[i] = G1[i] / sqrt(dot3(G1, G1)); }
    cross3(nv, e1, e2);
    /* J[alpha][beta] = e_alpha . G_beta;  [dN/ds] = [dN/dxi] J^-1 */
    const real J11 = dot3(e1, G1), J12 = dot3(e1, G2), J21 = dot3(e2, G1), J22 = dot3(e2, G2);
    const real dj = J11 * J22 - J12 * J21;
    const real Ji[2][2] = {{J22 / dj, -J12 / dj}, {-J21 / dj, J11 / dj}};
    real B[2][KERN_MAX_NODES];
    for (int a = 0; a < nn; a++)
      for (int al = 0; al < 2; al++) B[al][a] = dx[a] * Ji[0][al] + de[a] * Ji[1][al];
    /* F = R + H, E from displacement gradients (see strain_from_gradients) */
    real F[2][3] = {{0, 0, 0}, {0, 0, 0}}, H[2][3] = {{0, 0, 0}, {0, 0, 0}}, R[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (int al = 0; al < 2; al++)
      for (int a = 0; a < nn; a++)
        for (int i = 0; i < 3; i++) { H[al][i] += B[al][a] * u[3 * a + i]; R[al][i] += B[al][a] * X[3 * a + i]; }
    for (int al = 0; al < 2; al++)
      for (int i = 0; i < 3; i++) F[al][i] = R[al][i] + H[al][i];
    const real Ev[3] = {dot3(R[0], H[0]) + 0.5 * dot3(H[0], H[0]), dot3(R[1], H[1]) + 0.5 * dot3(H[1], H[1]),
                        dot3(R[0], H[1]) + dot3(H[0], R[1]) + dot3(H[0], H[1])};
    real S[3], D[9];
    const int st = wrinkle_stress_point(Ev, s->E, s->nu, sigma0, s->wrinkle, S, D);
    if (wstate && s->wrinkle) wstate[g] = (unsigned char)st;
    const real wt = s->t * detJ * rule->w[g];
    real Bm[3][3 * KERN_MAX_NODES];
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) {
        Bm[0][3 * a + i] = B[0][a] * F[0][i];
        Bm[1][3 * a + i] = B[1][a] * F[1][i];
        Bm[2][3 * a + i] = B[0][a] * F[1][i] + B[1][a] * F[0][i];
      }
    for (int p = 0; p < nd; p++)
      r[p] += wt * (Bm[0][p] * S[0] + Bm[1][p] * S[1] + Bm[2][p] * S[2]);
    if (!K) continue;
    const real Sm[2][2] = {{S[0], S[2]}, {S[2], S[1]}};
    for (int p = 0; p < nd; p++)
      for (int q = 0; q < nd; q++) {
        real v = 0;
        for (int k = 0; k < 3; k++)
          for (int l = 0; l < 3; l++) v += Bm[k][p] * D[3 * k + l] * Bm[l][q];
        if (p % 3 == q % 3) {
          const int a = p / 3, b = q / 3;
          for (int al = 0; al < 2; al++)
            for (int be = 0; be < 2; be++) v += B[al][a] * Sm[al][be] * B[be][b];
        }
        K[p * nd + q] += wt * v;
      }
  }
  return KERN_OK;
}

/* ---------- hourglass damping (M3D4) ---------- */

static real dot4(const real *a, const real *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

int membrane_hourglass_mode(const real *X, real g[4])
{
  /* the mean plane: e1 along the mean of the edges 1-2 and 4-3, n along the diagonals' cross
   * product, e2 = n x e1; nodal coordinates (x, y) about the centroid */
  real c[3], d1[3], d2[3], nr[3], n[3], e1r[3], e1[3], e2[3], ar[3], a[3];
  for (int k = 0; k < 3; k++) {
    c[k] = 0.25 * (X[k] + X[3 + k] + X[6 + k] + X[9 + k]);
    d1[k] = X[6 + k] - X[k];
    d2[k] = X[9 + k] - X[3 + k];
    ar[k] = X[3 + k] - X[k] + X[6 + k] - X[9 + k];
  }
  nr[0] = d1[1] * d2[2] - d1[2] * d2[1];
  nr[1] = d1[2] * d2[0] - d1[0] * d2[2];
  nr[2] = d1[0] * d2[1] - d1[1] * d2[0];
  const real size2 = dot3(d1, d1) + dot3(d2, d2);
  if (!(size2 > 0) || !isfinite(size2) || !(dot3(nr, nr) > 1e-12 * size2 * size2)) return KERN_INVERTED;
  if (kernel_unit_vector(nr, n) != KERN_OK || kernel_unit_vector(ar, a) != KERN_OK) return KERN_INVERTED;
  const real an = dot3(a, n);
  for (int k = 0; k < 3; k++) e1r[k] = a[k] - an * n[k];
  if (kernel_unit_vector(e1r, e1) != KERN_OK) return KERN_INVERTED;
  e2[0] = n[1] * e1[2] - n[2] * e1[1];
  e2[1] = n[2] * e1[0] - n[0] * e1[2];
  e2[2] = n[0] * e1[1] - n[1] * e1[0];
  real x[4], y[4];
  for (int q = 0; q < 4; q++) {
    real r[3] = {X[3 * q] - c[0], X[3 * q + 1] - c[1], X[3 * q + 2] - c[2]};
    x[q] = dot3(r, e1);
    y[q] = dot3(r, e2);
  }
  /* Gram-Schmidt: (1,1,1,1)/2, then x, then y (both already orthogonal to the constant) */
  real xx = dot4(x, x);
  if (!(xx > 1e-12 * size2)) return KERN_INVERTED;
  const real ix = 1 / sqrt(xx);
  for (int q = 0; q < 4; q++) x[q] *= ix;
  const real yx = dot4(y, x);
  for (int q = 0; q < 4; q++) y[q] -= yx * x[q];
  real yy = dot4(y, y);
  if (!(yy > 1e-12 * size2)) return KERN_INVERTED;
  const real iy = 1 / sqrt(yy);
  for (int q = 0; q < 4; q++) y[q] *= iy;
  const real G[4] = {0.5, -0.5, 0.5, -0.5};
  const real gx = dot4(G, x), gy = dot4(G, y);   /* G . (1,1,1,1) = 0 */
  for (int q = 0; q < 4; q++) g[q] = G[q] - gx * x[q] - gy * y[q];
  const real gg = dot4(g, g);
  if (!(gg > 1e-6)) return KERN_INVERTED;   /* >= 1/2 for any convex quad */
  const real ig = 1 / sqrt(gg);
  for (int q = 0; q < 4; q++) g[q] *= ig;
  return KERN_OK;
}

void membrane_hourglass_force(const real s[4], const real *v, real cv, real *r, real *K)
{
  for (int k = 0; k < 3; k++) {
    const real h = s[0] * v[k] + s[1] * v[3 + k] + s[2] * v[6 + k] + s[3] * v[9 + k];
    for (int a = 0; a < 4; a++) r[3 * a + k] += s[a] * h;
    if (K)
      for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) K[(3 * a + k) * 12 + 3 * b + k] += cv * (s[a] * s[b]);
  }
}

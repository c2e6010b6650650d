/* t002_membrane_objectivity: rigid translation + large rotation of the current state rotates r
 * and K with it (r -> Q r, K -> Q K Q^T); rotating reference and state together does too; an
 * unstressed element moved rigidly has zero force (all membrane types, wrinkling on and off). */
#include "lib/kernel_util.h"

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
  const int *types = memb_types;
  real Q0[9], R[9];
  rotation(0.2, 0.9, -0.4, 0.7, Q0);
  rotation(-1, 0.5, 2, 2.6, R); /* ~150 degrees */
  const real c[3] = {3.0, -7.0, 11.0};
  const real F[9] = {1.07, 0.05, 0, -0.02, 1.04, 0, 0, 0, 1};
  for (int w = 0; w < 2; w++)
    for (int it = 0; it < ELEM_NMEMB; it++) {
      const int type = types[it], nn = kernel_nnode(type), nd = 3 * nn;
      membrane_sec s = {2.0e8, 0.3, 3e-5, 900.0, w, 0, 0};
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

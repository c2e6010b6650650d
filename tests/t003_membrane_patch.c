/* t003_membrane_patch: a uniform in-plane stretch of a flat, distorted element in a general 3-D
 * orientation gives at every Gauss point the analytic Green strain and SVK stress (compared
 * as principal values and invariants, since the local frame follows G1); an element aligned
 * with its frame gives the analytic components; areas match the shoelace area. */
#include "lib/kernel_util.h"

static void principal2(real a, real b, real c, real *l1, real *l2)
{ const real m = 0.5 * (a + b), d = 0.5 * (a - b), R = sqrt(d * d + c * c); *l1 = m + R; *l2 = m - R; }

int main(void)
{
  const int *types = memb_types;
  real Q[9];
  rotation(0.5, -0.3, 0.81, 1.9, Q);
  const real E = 2.068e8, nu = 0.3, t = 3.048e-5, sig0 = 1000.0;
  const real Fd[9] = {1.06, 0.03, 0, 0.01, 0.98, 0, 0, 0, 1}; /* in-plane F */
  /* analytic: C = Fd^T Fd (2x2), E = (C - I)/2, S = D E + sig0 I */
  real C11 = 0, C22 = 0, C12 = 0;
  for (int k = 0; k < 2; k++) { C11 += Fd[3 * k] * Fd[3 * k]; C22 += Fd[3 * k + 1] * Fd[3 * k + 1]; C12 += Fd[3 * k] * Fd[3 * k + 1]; }
  const real E11 = 0.5 * (C11 - 1), E22 = 0.5 * (C22 - 1), E12 = 0.5 * C12;
  const real cD = E / (1 - nu * nu);
  const real S11 = cD * (E11 + nu * E22) + sig0, S22 = cD * (E22 + nu * E11) + sig0, S12 = cD * (1 - nu) * E12;
  real eA1, eA2, sA1, sA2;
  principal2(E11, E22, E12, &eA1, &eA2);
  principal2(S11, S22, S12, &sA1, &sA2);
  membrane_sec s = {E, nu, t, 1.0, 0, 0, 0};
  for (int pass = 0; pass < 2; pass++)
    for (int it = 0; it < ELEM_NMEMB; it++) {
      const int type = types[it], nn = kernel_nnode(type), ng = kernel_ngauss(type);
      real Xl[27], X[27], u[27], Eg[27], Sg[27], pr[18];
      if (pass == 0) {
        make_element(type, 0.4, 0.0, Q, Xl, X); /* distorted, flat, rotated */
        if (nn > 4) { /* straight-sided Q8, Q9, T6 with mid-side nodes off centre would be curved: place
                       * them on the chords (off centre: the map is not affine, the field still linear) */
          static const int eq[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, et[3][2] = {{0, 1}, {1, 2}, {2, 0}};
          const int nc = is_tri(type) ? 3 : 4;
          for (int k = 0; k < nc; k++) {
            const int *e = nc == 3 ? et[k] : eq[k];
            for (int i = 0; i < 3; i++) Xl[3 * (nc + k) + i] = 0.45 * Xl[3 * e[0] + i] + 0.55 * Xl[3 * e[1] + i];
          }
          if (nn == 9) for (int i = 0; i < 3; i++) Xl[24 + i] = 0.26 * (Xl[i] + Xl[3 + i] + Xl[6 + i] + Xl[9 + i]);
          for (int a = 0; a < nn; a++) { matvec3(Q, Xl + 3 * a, X + 3 * a); X[3 * a] += 0.7; X[3 * a + 1] -= 1.3; X[3 * a + 2] += 2.1; }
        }
      } else {
        const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        make_element(type, 0.0, 0.0, I, Xl, X); /* undistorted, aligned: G1 along x */
      }
      deform(nn, Fd, pass == 0 ? Q : (const real[9]){1, 0, 0, 0, 1, 0, 0, 0, 1}, Xl, 0.0, u);
      EXPECT(membrane_stress_elem(type, X, u, &s, sig0, Eg, Sg, pr, NULL) == KERN_OK, "rc");
      for (int g = 0; g < ng; g++) {
        real l1, l2;
        principal2(Eg[3 * g], Eg[3 * g + 1], Eg[3 * g + 2], &l1, &l2);
        EXPECT(fabs(l1 - eA1) < 1e-12 && fabs(l2 - eA2) < 1e-12, "%s pass %d gp %d: principal strains %.15g %.15g, want %.15g %.15g", kernel_name(type), pass, g, l1, l2, eA1, eA2);
        EXPECT(fabs(pr[2 * g] - sA1) < 1e-9 * fabs(sA1) && fabs(pr[2 * g + 1] - sA2) < 1e-9 * fabs(sA1), "%s pass %d gp %d: principal stresses %.10g %.10g, want %.10g %.10g", kernel_name(type), pass, g, pr[2 * g], pr[2 * g + 1], sA1, sA2);
        if (pass == 1) {
          EXPECT(fabs(Eg[3 * g] - E11) + fabs(Eg[3 * g + 1] - E22) + fabs(Eg[3 * g + 2] - E12) < 1e-13, "%s gp %d: strain components", kernel_name(type), g);
          EXPECT(fabs(Sg[3 * g] - S11) + fabs(Sg[3 * g + 1] - S22) + fabs(Sg[3 * g + 2] - S12) < 1e-9 * fabs(S11), "%s gp %d: stress components", kernel_name(type), g);
        }
      }
      /* area: shoelace on the corner nodes in the local plane (straight edges) */
      const int nc = is_tri(type) ? 3 : 4;
      real A = 0;
      for (int a = 0; a < nc; a++) { const int b = (a + 1) % nc; A += 0.5 * (Xl[3 * a] * Xl[3 * b + 1] - Xl[3 * b] * Xl[3 * a + 1]); }
      EXPECT(fabs(membrane_area_elem(type, X) - A) < 1e-13, "%s: area %.15g, want %.15g", kernel_name(type), membrane_area_elem(type, X), A);
      /* the force of a uniform state: sum_a r_a = 0 */
      real r[27], sf[3] = {0, 0, 0};
      membrane_force_elem(type, X, u, &s, sig0, r, NULL, NULL);
      for (int a = 0; a < nn; a++) for (int i = 0; i < 3; i++) sf[i] += r[3 * a + i];
      EXPECT(norm(3, sf) < 1e-12 * norm(3 * nn, r), "%s: net force", kernel_name(type));
    }
  return nfail ? 1 : 0;
}

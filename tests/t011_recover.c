/* t011_recover: the frames' per-element stress and strain (kernels/recover.c) against closed
 * forms. On M3D3, M3D4 and M3D9, distorted and placed in a rotated plane (rotation Q), under
 * the uniform in-plane deformation Fd of the local axes:
 *   - taut (Fd = [[1.1, 0.05], [0, 1.05]]): green_lagrange_strain = Q E Q^T with E = (Fd^T Fd - I)/2,
 *     cauchy_stress = Q (Fd S Fd^T / det Fd) Q^T with S the plane-stress SVK stress, principal
 *     values of S, fractions (1, 0, 0); with wrinkling off the same;
 *   - wrinkled (diag(1.1, 0.9)): uniaxial tension E l1 along e1, sigma_11 = E E11 1.21/0.99,
 *     fractions (0, 1, 0);
 *   - slack (diag(0.9, 0.95)): zero stress, the strain still (Fd^T Fd - I)/2, fractions (0, 0, 1);
 *   - a rigid rotation R of the deformed element: stress R sigma R^T, strain unchanged (1e-12);
 *   - cables: stretched 4 %: N/A along the chord, Eg along the reference chord; compressed and
 *     tension-only: slack, no stress; compressed and not tension-only: E Eg l/L < 0;
 *   - a NaN displacement gives KERN_NONFINITE and a collinear triangle KERN_INVERTED, outputs 0.
 * All to 1e-12 of the largest component. */
#include "lib/kernel_util.h"
#include "recover.h"

/* the 6 components (XX YY ZZ XY YZ XZ) of Q T Q^T, T 3x3 row-major */
static void push6(const real Q[9], const real T[9], real out[6])
{
  real M[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      real v = 0;
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) v += Q[3 * i + a] * T[3 * a + b] * Q[3 * j + b];
      M[3 * i + j] = v;
    }
  out[0] = M[0]; out[1] = M[4]; out[2] = M[8]; out[3] = M[1]; out[4] = M[5]; out[5] = M[2];
}

static real maxabs(int n, const real *a)
{ real m = 0; for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i])); return m; }

static void expect6(const char *what, const real *got, const real *want)
{
  const real sc = fmax(maxabs(6, want), 1e-300);
  EXPECT(diffnorm(6, got, want) <= 1e-12 * sc, "%s: (%.15g %.15g %.15g %.15g %.15g %.15g), want (%.15g %.15g %.15g %.15g %.15g %.15g)",
         what, got[0], got[1], got[2], got[3], got[4], got[5], want[0], want[1], want[2], want[3], want[4], want[5]);
}

int main(void)
{
  const int *types = memb_types;
  const real Em = 1e6, nu = 0.3, c = Em / (1 - nu * nu);
  real Q[9], R[9];
  rotation(0.3, -0.5, 0.8, 0.7, Q);
  rotation(-0.2, 0.9, 0.1, 1.3, R);
  for (int it = 0; it < ELEM_NMEMB; it++) {
    const int type = types[it], nn = kernel_nnode(type);
    const char *nm = kernel_name(type);
    real Xl[27], X[27], u[27], sig[6], eps[6], pr[2], fr[3], want[6], wante[6];
    make_element(type, 0.3, 0.0, Q, Xl, X);
    membrane_sec s = {Em, nu, 0.001, 100, 1, 0, 0};
    /* taut */
    const real F[9] = {1.1, 0.05, 0, 0, 1.05, 0, 0, 0, 1};
    deform(nn, F, Q, Xl, 0.0, u);
    for (int wr = 1; wr >= 0; wr--) {
      s.wrinkle = wr;
      EXPECT(recover_membrane_elem(type, X, u, &s, 0, sig, eps, pr, fr) == KERN_OK, "%s taut: status", nm);
      const real E11 = 0.5 * (F[0] * F[0] - 1), E22 = 0.5 * (F[1] * F[1] + F[4] * F[4] - 1), E12 = 0.5 * F[0] * F[1];
      const real S11 = c * (E11 + nu * E22), S22 = c * (E22 + nu * E11), S12 = c * (1 - nu) * E12;
      const real J = F[0] * F[4];
      /* Fd S Fd^T / J in the local axes (2x2 block) */
      const real f[2][2] = {{F[0], F[1]}, {F[3], F[4]}}, S[2][2] = {{S11, S12}, {S12, S22}};
      real T[9] = {0}, Te[9] = {E11, E12, 0, E12, E22, 0, 0, 0, 0};
      for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
          for (int k = 0; k < 2; k++)
            for (int l = 0; l < 2; l++) T[3 * i + j] += f[i][k] * S[k][l] * f[j][l] / J;
      push6(Q, T, want);
      push6(Q, Te, wante);
      char what[64];
      snprintf(what, sizeof what, "%s taut (wrinkle %d) stress", nm, wr);
      expect6(what, sig, want);
      snprintf(what, sizeof what, "%s taut (wrinkle %d) strain", nm, wr);
      expect6(what, eps, wante);
      const real m = 0.5 * (S11 + S22), d = hypot(0.5 * (S11 - S22), S12);
      EXPECT(fabs(pr[0] - (m + d)) <= 1e-12 * (m + d) && fabs(pr[1] - (m - d)) <= 1e-12 * (m + d),
             "%s taut: principal %.15g %.15g, want %.15g %.15g", nm, pr[0], pr[1], m + d, m - d);
      EXPECT(fr[0] == 1 && fr[1] == 0 && fr[2] == 0, "%s taut: fractions %g %g %g", nm, fr[0], fr[1], fr[2]);
      if (wr) {   /* objectivity: rotate the deformed element rigidly */
        real u2[27], sig2[6], eps2[6], Tr[9] = {want[0], want[3], want[5], want[3], want[1], want[4], want[5], want[4], want[2]};
        for (int a = 0; a < nn; a++) {
          real x[3] = {X[3 * a] + u[3 * a], X[3 * a + 1] + u[3 * a + 1], X[3 * a + 2] + u[3 * a + 2]}, y[3];
          matvec3(R, x, y);
          for (int i = 0; i < 3; i++) u2[3 * a + i] = y[i] - X[3 * a + i];
        }
        EXPECT(recover_membrane_elem(type, X, u2, &s, 0, sig2, eps2, NULL, NULL) == KERN_OK, "%s rotated: status", nm);
        push6(R, Tr, want);
        snprintf(what, sizeof what, "%s rotated stress", nm);
        expect6(what, sig2, want);
        snprintf(what, sizeof what, "%s rotated strain", nm);
        expect6(what, eps2, wante);
      }
    }
    s.wrinkle = 1;
    /* wrinkled: diag(1.1, 0.9) */
    const real Fw[9] = {1.1, 0, 0, 0, 0.9, 0, 0, 0, 1};
    deform(nn, Fw, Q, Xl, 0.0, u);
    EXPECT(recover_membrane_elem(type, X, u, &s, 0, sig, eps, pr, fr) == KERN_OK, "%s wrinkled: status", nm);
    {
      const real E11 = 0.5 * (1.21 - 1), E22 = 0.5 * (0.81 - 1);
      const real T[9] = {Em * E11 * 1.21 / 0.99, 0, 0, 0, 0, 0, 0, 0, 0}, Te[9] = {E11, 0, 0, 0, E22, 0, 0, 0, 0};
      push6(Q, T, want);
      push6(Q, Te, wante);
      expect6("wrinkled stress", sig, want);
      expect6("wrinkled strain", eps, wante);
      EXPECT(fabs(pr[0] - Em * E11) <= 1e-12 * Em * E11 && fabs(pr[1]) <= 1e-12 * Em * E11,
             "%s wrinkled: principal %.15g %.3g, want %.15g 0", nm, pr[0], pr[1], Em * E11);
      EXPECT(fr[0] == 0 && fr[1] == 1 && fr[2] == 0, "%s wrinkled: fractions %g %g %g", nm, fr[0], fr[1], fr[2]);
    }
    /* slack: diag(0.9, 0.95) */
    const real Fs[9] = {0.9, 0, 0, 0, 0.95, 0, 0, 0, 1};
    deform(nn, Fs, Q, Xl, 0.0, u);
    EXPECT(recover_membrane_elem(type, X, u, &s, 0, sig, eps, pr, fr) == KERN_OK, "%s slack: status", nm);
    {
      const real Te[9] = {0.5 * (0.81 - 1), 0, 0, 0, 0.5 * (0.9025 - 1), 0, 0, 0, 0};
      push6(Q, Te, wante);
      expect6("slack strain", eps, wante);
      EXPECT(maxabs(6, sig) == 0 && pr[0] == 0 && pr[1] == 0, "%s slack: stress %g", nm, maxabs(6, sig));
      EXPECT(fr[0] == 0 && fr[1] == 0 && fr[2] == 1, "%s slack: fractions %g %g %g", nm, fr[0], fr[1], fr[2]);
    }
    /* NaN */
    u[1] = NAN;
    EXPECT(recover_membrane_elem(type, X, u, &s, 0, sig, eps, pr, fr) == KERN_NONFINITE && maxabs(6, sig) == 0 &&
               maxabs(6, eps) == 0 && maxabs(3, fr) == 0, "%s NaN: not KERN_NONFINITE with zero outputs", nm);
  }
  {
    const real Xt[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2}, ut[9] = {0};
    membrane_sec s = {Em, nu, 0.001, 100, 1, 0, 0};
    real sig[6];
    EXPECT(recover_membrane_elem(ELEM_M3D3, Xt, ut, &s, 0, sig, NULL, NULL, NULL) == KERN_INVERTED, "collinear T3 accepted");
    EXPECT(recover_membrane_elem(ELEM_T3D2, Xt, ut, &s, 0, sig, NULL, NULL, NULL) == KERN_INVERTED, "T3D2 as a membrane");
  }
  /* cables: chord (0.3, 0.4, 1.2) (L = 1.3) */
  {
    const real Xc[6] = {1, 2, 3, 1.3, 2.4, 4.2}, t[3] = {0.3 / 1.3, 0.4 / 1.3, 1.2 / 1.3};
    const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int k = 0; k < 3; k++) {
      const real lam = k == 0 ? 1.04 : 0.95;
      cable_sec cs = {1e9, 1e-6, 1400, k < 2, 0};
      real uc[6] = {0, 0, 0}, sig[6], eps[6], fr[3], T[9], Te[9], want[6], wante[6];
      for (int i = 0; i < 3; i++) uc[3 + i] = (lam - 1) * (Xc[3 + i] - Xc[i]);
      EXPECT(recover_cable_elem(Xc, uc, &cs, sig, eps, fr) == KERN_OK, "cable %d: status", k);
      const real Eg = 0.5 * (lam * lam - 1), S = (k == 1) ? 0 : 1e9 * Eg;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) { T[3 * i + j] = S * lam * t[i] * t[j]; Te[3 * i + j] = Eg * t[i] * t[j]; }
      push6(I, T, want);
      push6(I, Te, wante);
      if (k == 1) EXPECT(maxabs(6, sig) == 0, "slack cable: stress %g", maxabs(6, sig));
      else expect6(k == 0 ? "stretched cable stress" : "compressed cable stress", sig, want);
      expect6("cable strain", eps, wante);
      EXPECT(fr[0] == (k != 1) && fr[1] == 0 && fr[2] == (k == 1), "cable %d: fractions %g %g %g", k, fr[0], fr[1], fr[2]);
    }
    const real Xz[6] = {1, 1, 1, 1, 1, 1}, uz[6] = {0};
    cable_sec cs = {1e9, 1e-6, 1400, 1, 0};
    real sig[6];
    EXPECT(recover_cable_elem(Xz, uz, &cs, sig, NULL, NULL) == KERN_INVERTED, "zero-length cable accepted");
  }
  return nfail ? 1 : 0;
}

/* t004_wrinkle: tension-field answers. Pure shear of a square: uniaxial tension E*E1 along 45
 * degrees (S11 = S22 = S12 = sigma/2), zero minor stress; stretch diag(1+e, 1-e): uniaxial
 * S11 = E*E11; biaxial compression: zero stress, state slack; biaxial tension: taut;
 * continuity at the taut/wrinkled and wrinkled/slack borders (to the strain step); no NaN for
 * equal principal strains; the point law tangent Dt = finite difference of S in the taut and
 * wrinkled states, and in the slack state S = 0 with Dt = WRINKLE_SLACK_ETA D (the tangent's
 * regularization). */
#include "lib/kernel_util.h"

int main(void)
{
  const int *types = memb_types;
  const real Em = 1000.0, nu = 0.3;
  membrane_sec s = {Em, nu, 0.01, 1.0, 1, 0, 0};
  const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int it = 0; it < ELEM_NMEMB; it++) {
    const int type = types[it], nn = kernel_nnode(type), ng = kernel_ngauss(type);
    real Xl[27], X[27], u[27], Eg[27], Sg[27], pr[18];
    unsigned char ws[9];
    make_element(type, 0.0, 0.0, I, Xl, X);
    /* pure shear F = [[1, g/2], [g/2, 1]]: E = [[g^2/8, g/2], [g/2, g^2/8]] */
    const real gam = 0.04;
    const real Fps[9] = {1, gam / 2, 0, gam / 2, 1, 0, 0, 0, 1};
    deform(nn, Fps, I, Xl, 0.0, u);
    membrane_stress_elem(type, X, u, &s, 0, Eg, Sg, pr, ws);
    const real sig = Em * (gam / 2 + gam * gam / 8);
    for (int g = 0; g < ng; g++) {
      EXPECT(ws[g] == WRINKLE_WRINKLED, "%s pure shear: state %d", kernel_name(type), ws[g]);
      for (int k = 0; k < 3; k++)
        EXPECT(fabs(Sg[3 * g + k] - sig / 2) < 1e-10 * sig, "%s pure shear: S[%d] = %.12g, want %.12g", kernel_name(type), k, Sg[3 * g + k], sig / 2);
      EXPECT(fabs(pr[2 * g] - sig) < 1e-10 * sig && fabs(pr[2 * g + 1]) < 1e-10 * sig, "%s pure shear: principal %.12g %.3g", kernel_name(type), pr[2 * g], pr[2 * g + 1]);
    }
    /* without wrinkling the same state has a compressive minor stress */
    s.wrinkle = 0;
    membrane_stress_elem(type, X, u, &s, 0, NULL, NULL, pr, NULL);
    EXPECT(pr[1] < -0.1 * sig, "%s: plain SVK pure shear minor stress %.3g should be compressive", kernel_name(type), pr[1]);
    s.wrinkle = 1;
    /* diag(1+e, 1-e) */
    const real e = 0.02;
    const real Fu[9] = {1 + e, 0, 0, 0, 1 - e, 0, 0, 0, 1};
    deform(nn, Fu, I, Xl, 0.0, u);
    membrane_stress_elem(type, X, u, &s, 0, Eg, Sg, pr, ws);
    const real s1 = Em * (e + e * e / 2);
    for (int g = 0; g < ng; g++) {
      EXPECT(ws[g] == WRINKLE_WRINKLED, "%s uniaxial: state %d", kernel_name(type), ws[g]);
      EXPECT(fabs(Sg[3 * g] - s1) < 1e-10 * s1 && fabs(Sg[3 * g + 1]) < 1e-10 * s1 && fabs(Sg[3 * g + 2]) < 1e-10 * s1,
             "%s uniaxial: S = %.12g %.3g %.3g, want %.12g 0 0", kernel_name(type), Sg[3 * g], Sg[3 * g + 1], Sg[3 * g + 2], s1);
    }
    /* biaxial compression */
    const real Fc[9] = {0.97, 0.01, 0, 0, 0.98, 0, 0, 0, 1};
    deform(nn, Fc, I, Xl, 0.0, u);
    membrane_stress_elem(type, X, u, &s, 0, Eg, Sg, pr, ws);
    for (int g = 0; g < ng; g++) {
      EXPECT(ws[g] == WRINKLE_SLACK, "%s compression: state %d", kernel_name(type), ws[g]);
      EXPECT(Sg[3 * g] == 0 && Sg[3 * g + 1] == 0 && Sg[3 * g + 2] == 0, "%s compression: stress not 0", kernel_name(type));
    }
    /* biaxial tension: taut, full SVK */
    const real Ft[9] = {1.02, 0, 0, 0, 1.01, 0, 0, 0, 1};
    deform(nn, Ft, I, Xl, 0.0, u);
    membrane_stress_elem(type, X, u, &s, 0, Eg, Sg, pr, ws);
    for (int g = 0; g < ng; g++) EXPECT(ws[g] == WRINKLE_TAUT, "%s tension: state %d", kernel_name(type), ws[g]);
  }
  /* point law: borders, degenerate strains, tangent */
  real S[3], D[9], Sa[3], Sb[3];
  for (int k = 0; k < 2; k++) {
    const real e1 = 0.01, d = 1e-9;
    const real Ea[3] = {e1, -nu * e1 + d, 0}, Eb[3] = {e1, -nu * e1 - d, 0};
    int sa = wrinkle_stress_point(Ea, Em, nu, 0, 1, Sa, NULL), sb = wrinkle_stress_point(Eb, Em, nu, 0, 1, Sb, NULL);
    EXPECT(sa == WRINKLE_TAUT && sb == WRINKLE_WRINKLED, "border states %d %d", sa, sb);
    EXPECT(fabs(Sa[0] - Sb[0]) + fabs(Sa[1] - Sb[1]) < 10 * Em * d, "taut/wrinkled border discontinuous");
    EXPECT(fabs(Sb[0] - Em * e1) < 1e-5, "wrinkled at the border: %.12g, want %.12g", Sb[0], Em * e1);
    const real Ec[3] = {d, -0.01, 0}, Ed[3] = {-d, -0.01, 0};
    sa = wrinkle_stress_point(Ec, Em, nu, 0, 1, Sa, NULL); sb = wrinkle_stress_point(Ed, Em, nu, 0, 1, Sb, NULL);
    EXPECT(sa == WRINKLE_WRINKLED && sb == WRINKLE_SLACK, "slack border states %d %d", sa, sb);
    EXPECT(fabs(Sa[0] - Sb[0]) + fabs(Sa[1] - Sb[1]) + fabs(Sa[2] - Sb[2]) < 10 * Em * d, "wrinkled/slack border discontinuous");
  }
  const real deg[5][3] = {{0, 0, 0}, {0.01, 0.01, 0}, {-0.01, -0.01, 0}, {1e-300, 1e-300, 0}, {-0.01, 0.0, 0}};
  for (int k = 0; k < 5; k++)
    for (int ps = 0; ps < 2; ps++) {
      wrinkle_stress_point(deg[k], Em, nu, ps ? 3.0 : 0.0, 1, S, D);
      int ok = 1;
      for (int i = 0; i < 3; i++) ok &= isfinite(S[i]);
      for (int i = 0; i < 9; i++) ok &= isfinite(D[i]);
      EXPECT(ok, "non-finite stress for strain %g %g %g", deg[k][0], deg[k][1], deg[k][2]);
    }
  /* Dt = dS/dEv by central differences over random strains in every state */
  int seen[3] = {0, 0, 0};
  for (int trial = 0; trial < 300; trial++) {
    real Ev[3] = {0.05 * rnd(), 0.05 * rnd(), 0.05 * rnd()}, Ep[3], Fd[9];
    const real sg0 = trial % 3 == 0 ? 5.0 * rnd() : 0.0;
    const int st = wrinkle_stress_point(Ev, Em, nu, sg0, 1, S, D);
    const real h = 1e-8;
    int same = 1;
    for (int j = 0; j < 3; j++) {
      memcpy(Ep, Ev, sizeof Ep); Ep[j] += h; same &= wrinkle_stress_point(Ep, Em, nu, sg0, 1, Sa, NULL) == st;
      Ep[j] = Ev[j] - h;                    same &= wrinkle_stress_point(Ep, Em, nu, sg0, 1, Sb, NULL) == st;
      for (int i = 0; i < 3; i++) Fd[3 * i + j] = (Sa[i] - Sb[i]) / (2 * h);
    }
    if (!same) continue; /* too close to a border for a central difference */
    seen[st]++;
    if (st == WRINKLE_SLACK) {
      const real c = Em / (1 - nu * nu), eta = WRINKLE_SLACK_ETA;
      const real want[9] = {eta * c, eta * c * nu, 0, eta * c * nu, eta * c, 0, 0, 0, eta * c * 0.5 * (1 - nu)};
      EXPECT(S[0] == 0 && S[1] == 0 && S[2] == 0 && diffnorm(9, D, want) < 1e-12 * norm(9, want),
             "slack: S = %g %g %g, Dt off eta D by %.3e", S[0], S[1], S[2], diffnorm(9, D, want));
      continue;
    }
    EXPECT(diffnorm(9, D, Fd) < 1e-6 * (norm(9, D) + 1e-3 * Em), "state %d: point tangent off by %.3e", st, diffnorm(9, D, Fd) / norm(9, D));
  }
  EXPECT(seen[0] > 10 && seen[1] > 10 && seen[2] > 10, "random strains missed a state: %d %d %d", seen[0], seen[1], seen[2]);
  return nfail ? 1 : 0;
}

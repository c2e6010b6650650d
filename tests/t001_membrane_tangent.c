/* t001_membrane_tangent: membrane K = central finite difference of r (rel. error < 1e-6) for
 * M3D3/M3D4/M3D9 on curved, distorted, rotated elements, taut (with and without prestress and
 * wrinkling), wrinkled (uniaxial, pure shear); each case checks the intended state. Slack: no
 * force at all, and K = WRINKLE_SLACK_ETA times the material stiffness of the unwrinkled law
 * at the same state (the regularized tangent; the geometric part is 0 with no stress). */
#include "lib/kernel_util.h"

static const membrane_sec sec0 = {1000.0, 0.3, 0.01, 1.0, 0, 0, 0};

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
  if (want == WRINKLE_SLACK) {
    /* the unwrinkled law's tangent at the same state is K_mat + K_geo; the slack tangent is
     * eta K_mat (no stress, no geometric part): within the ~10 % K_geo makes at
     * these strains of eta K_plain, and nowhere near it */
    membrane_sec plain = *s;
    plain.wrinkle = 0;
    real Kp[729], rr[27];
    membrane_force_elem(type, X, u, &plain, sigma0, rr, Kp, NULL);
    for (int k = 0; k < nd * nd; k++) Kfd[k] = WRINKLE_SLACK_ETA * Kp[k];
    real rn = norm(nd, r), e = diffnorm(nd * nd, K, Kfd) / norm(nd * nd, Kfd);
    EXPECT(rn == 0, "%s %s: slack force %.3e, want 0", kernel_name(type), what, rn);
    EXPECT(e < 0.25, "%s %s: |K - eta K_plain|/|eta K_plain| = %.3e", kernel_name(type), what, e);
    real asym = 0;
    for (int p = 0; p < nd; p++) for (int q = 0; q < nd; q++) asym += fabs(K[p * nd + q] - K[q * nd + p]);
    EXPECT(asym <= 1e-12 * norm(nd * nd, K) * nd, "%s %s: K not symmetric", kernel_name(type), what);
    return e;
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
  const int *types = memb_types;
  real Q[9];
  rotation(0.3, -0.5, 0.8, 2.1, Q);
  const real Ftaut[9] = {1.08, 0.04, 0, 0.02, 1.05, 0, 0, 0, 1};
  const real Funi[9] = {1.05, 0, 0, 0, 0.97, 0, 0, 0, 1};
  const real Fshear[9] = {1, 0.1, 0, 0, 1, 0, 0, 0, 1};
  const real Fshear2[9] = {1, 0.05, 0, 0.05, 1, 0, 0, 0, 1};
  const real Fslack[9] = {0.95, 0.01, 0, 0, 0.96, 0, 0, 0, 1};
  membrane_sec sw = sec0; sw.wrinkle = 1;
  for (int it = 0; it < ELEM_NMEMB; it++) {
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

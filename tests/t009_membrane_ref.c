/* t009_membrane_ref: the optimized membrane_force_elem equals the straightforward _ref twin to
 * round-off (r and K, relative 1e-12) for every membrane type, random curved elements and
 * states (taut, wrinkled, slack, prestress), and force-only calls give the same r; the
 * evaluation from the cached reference geometry (membrane_geom_elem + _geo, what the solver
 * runs) gives the same bits as membrane_force_elem, and reports a degenerate reference. */
#include "lib/kernel_util.h"

int main(void)
{
  const int *types = memb_types;
  for (int trial = 0; trial < 60; trial++) {
    const int type = types[trial % ELEM_NMEMB], nn = kernel_nnode(type), nd = 3 * nn;
    real Q[9], F[9], Xl[27], X[27], u[27], r[27], K[729], r2[27], K2[729], r3[27];
    unsigned char w1[9], w2[9];
    rotation(rnd(), rnd(), rnd() + 2, 3 * rnd(), Q);
    for (int i = 0; i < 9; i++) F[i] = (i % 4 == 0 ? 1 : 0) + 0.08 * rnd();
    F[8] = 1;
    make_element(type, 0.3, 0.3 * rnd(), Q, Xl, X);
    deform(nn, F, Q, Xl, 0.01, u);
    membrane_sec s = {1e4 * (1 + rnd() * 0.5), 0.25 + 0.25 * rnd(), 0.01, 1, trial % 2, 0, 0};
    const real sg0 = trial % 4 < 2 ? 0.0 : 20 * rnd();
    const int a = membrane_force_elem(type, X, u, &s, sg0, r, K, w1);
    const int b = membrane_force_elem_ref(type, X, u, &s, sg0, r2, K2, w2);
    membrane_force_elem(type, X, u, &s, sg0, r3, NULL, NULL);
    real geo[KERN_MAX_GP * (2 * KERN_MAX_NODES + 7)], r4[27], K4[729];
    unsigned char w4[9];
    EXPECT(membrane_geom_size(type) == kernel_ngauss(type) * (2 * nn + 7), "%s: geometry size", kernel_name(type));
    EXPECT(membrane_geom_elem(type, X, geo) == KERN_OK, "%s: geometry rc", kernel_name(type));
    EXPECT(membrane_force_elem_geo(type, geo, u, &s, sg0, r4, K4, w4) == KERN_OK, "%s: _geo rc", kernel_name(type));
    EXPECT(memcmp(r, r4, sizeof(real) * (size_t)nd) == 0 && memcmp(K, K4, sizeof(real) * (size_t)(nd * nd)) == 0,
           "%s trial %d: cached geometry gives other bits", kernel_name(type), trial);
    if (s.wrinkle) EXPECT(memcmp(w1, w4, (size_t)kernel_ngauss(type)) == 0, "%s: _geo states differ", kernel_name(type));
    if (trial < 3) {   /* a collapsed reference: both paths say inverted */
      real Xc[27];
      for (int i = 0; i < nd; i++) Xc[i] = (i % 3 == 0) ? X[i] : 0;   /* all nodes on a line */
      EXPECT(membrane_geom_elem(type, Xc, geo) == KERN_INVERTED, "%s: collapsed geometry not inverted", kernel_name(type));
      EXPECT(membrane_force_elem_geo(type, geo, u, &s, sg0, r4, NULL, NULL) == KERN_INVERTED, "%s: _geo of collapsed", kernel_name(type));
    }
    EXPECT(a == KERN_OK && b == KERN_OK, "rc %d %d", a, b);
    EXPECT(diffnorm(nd, r, r2) <= 1e-12 * norm(nd, r2), "%s trial %d: r differs from _ref by %.3e", kernel_name(type), trial, diffnorm(nd, r, r2) / norm(nd, r2));
    EXPECT(diffnorm(nd * nd, K, K2) <= 1e-12 * norm(nd * nd, K2), "%s trial %d: K differs from _ref by %.3e", kernel_name(type), trial, diffnorm(nd * nd, K, K2) / norm(nd * nd, K2));
    EXPECT(diffnorm(nd, r, r3) == 0, "%s: force-only call differs", kernel_name(type));
    if (s.wrinkle) EXPECT(memcmp(w1, w2, (size_t)kernel_ngauss(type)) == 0, "%s: states differ", kernel_name(type));
  }
  return nfail ? 1 : 0;
}

/* wrinkle.c: plane-stress St. Venant-Kirchhoff law with the tension-field wrinkling model.
 *
 * Strain Ev = (E11, E22, 2E12), stress S = (S11, S22, S12), local orthonormal frame.
 * Prestress sigma0 is written as an isotropic initial strain e0 = sigma0 (1 - nu) / E, so that
 * D (e0, e0, 0) = sigma0 (1, 1, 0); the state is decided on A = E + e0 I with principal values
 * l1 >= l2 and directions n1 = (c, s), n2 = (-s, c):
 *   taut      minor principal stress  E/(1-nu^2) (l2 + nu l1) > 0:  S = D A,  Dt = D
 *   slack     major principal strain  l1 <= 0:                      S = 0, Dt = eta D
 *   wrinkled  otherwise: uniaxial tension S = sig n1 (x) n1, sig = E l1,
 *             Dt = E a (x) a + (sig / R) b (x) b,  R = (l1 - l2)/2,
 *             a = (c^2, s^2, cs), b = (-cs, cs, (c^2 - s^2)/2)
 * (derivation in docs/THEORY.md; b (x) b is the rotation of n1). In the wrinkled state
 * l2 <= -nu l1 < l1, so R >= (1 + nu) l1 / 2 > 0 and sig / R <= 2E/(1+nu): no division by 0. */
#include <math.h>
#include "kernel.h"

/* The taut state (and the law without wrinkling): S = D E + sigma0 (1, 1, 0), Dt = D, with
 * D's entries c, cs = c nu, cg = c (1 - nu)/2. */
static inline int taut_point(const real Ev[3], real c, real cs, real cg, real sigma0, real S[3], real *Dt)
{
  S[0] = c * Ev[0] + cs * Ev[1] + sigma0;
  S[1] = cs * Ev[0] + c * Ev[1] + sigma0;
  S[2] = cg * Ev[2];
  if (Dt) {
    Dt[0] = c;  Dt[1] = cs; Dt[2] = 0;
    Dt[3] = cs; Dt[4] = c;  Dt[5] = 0;
    Dt[6] = 0;  Dt[7] = 0;  Dt[8] = cg;
  }
  return WRINKLE_TAUT;
}

int wrinkle_stress_point(const real Ev[3], real Emod, real nu, real sigma0, int wrinkle,
                         real S[3], real *Dt)
{
  const real c = Emod / (1 - nu * nu);
  const real cs = c * nu, cg = c * 0.5 * (1 - nu);
  if (!wrinkle) {
    return taut_point(Ev, c, cs, cg, sigma0, S, Dt);
  }
  const real e0 = Emod > 0 ? sigma0 * (1 - nu) / Emod : 0;
  const real a11 = Ev[0] + e0, a22 = Ev[1] + e0, a12 = 0.5 * Ev[2];
  const real m = 0.5 * (a11 + a22), d = 0.5 * (a11 - a22);
  const real R = sqrt(d * d + a12 * a12);
  const real l1 = m + R, l2 = m - R;
  if (l2 + nu * l1 > 0) { /* taut */
    return taut_point(Ev, c, cs, cg, sigma0, S, Dt);
  }
  if (l1 <= 0) { /* slack */
    /* no stress (DESIGN: slack carries none); the tangent keeps eta of the elastic one so
     * that Newton sees a tiny regular stiffness, not a singular one. It is not the derivative
     * of S (0): with S = eta D A, as before, the stress jumped by eta D A at the
     * wrinkled/slack border, ~1e-6 of the elastic stress, as much as NEWTON TOL, and the
     * settled airbag's Newton cycled between the two sides (docs/THEORY.md) */
    const real eta = WRINKLE_SLACK_ETA;
    S[0] = 0; S[1] = 0; S[2] = 0;
    if (Dt) {
      Dt[0] = eta * c;  Dt[1] = eta * cs; Dt[2] = 0;
      Dt[3] = eta * cs; Dt[4] = eta * c;  Dt[5] = 0;
      Dt[6] = 0;        Dt[7] = 0;        Dt[8] = eta * cg;
    }
    return WRINKLE_SLACK;
  }
  /* wrinkled: cos 2θ = d/R, sin 2θ = a12/R (R > 0 here, see above; guarded anyway) */
  real C2 = 1, S2 = 0, q = 0;
  const real sig = Emod * l1;
  if (R > 0) { const real ir = 1 / R; C2 = d * ir; S2 = a12 * ir; q = sig * ir; }
  const real av0 = 0.5 * (1 + C2), av1 = 0.5 * (1 - C2), av2 = 0.5 * S2;
  const real bv0 = -0.5 * S2, bv1 = 0.5 * S2, bv2 = 0.5 * C2;
  S[0] = sig * av0; S[1] = sig * av1; S[2] = sig * av2;
  if (Dt) {
    const real av[3] = {av0, av1, av2}, bv[3] = {bv0, bv1, bv2};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) Dt[3 * i + j] = Emod * av[i] * av[j] + q * bv[i] * bv[j];
  }
  return WRINKLE_WRINKLED;
}

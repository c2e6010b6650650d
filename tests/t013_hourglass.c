/* t013: the M3D4 hourglass damping of *DAMPING, HOURGLASS= (docs/THEORY.md, "Hourglass
 * damping"): membrane_hourglass_mode gives (1, -1, 1, -1)/2 on a square; on distorted, curved
 * and rotated quads a unit vector orthogonal to every nodal field linear in the element's
 * plane (the constant, x, y), unchanged by a rigid motion of the element and by the start
 * node of its numbering up to sign; a degenerate quad (collinear nodes, all at one point) is
 * KERN_INVERTED. membrane_hourglass_force: no force for velocities of a rigid motion in the
 * element's plane or of a uniform stretch rate, and for a velocity of pure hourglass shape
 * the force that dissipates c |s . v|^2 per component; its K is cv times the exact derivative
 * of the force by v (the force is linear in v). */
#include "lib/kernel_util.h"

static real dot4(const real *a, const real *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

int main(void)
{
  /* the square */
  const real sq[12] = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
  real g[4];
  EXPECT(membrane_hourglass_mode(sq, g) == KERN_OK, "square: not OK");
  for (int a = 0; a < 4; a++) EXPECT(fabs(g[a] - (a % 2 ? -0.5 : 0.5)) < 1e-15, "square: g[%d] = %.17g", a, g[a]);

  /* distorted, curved, rotated quads */
  for (int trial = 0; trial < 40; trial++) {
    real Q[9], Xl[12], X[12], g0[4];
    rotation(rnd(), rnd(), rnd(), 3 * rnd(), Q);
    make_element(ELEM_M3D4, 0.5 * (trial % 4) / 3.0, 0.2 * (trial % 3), Q, Xl, X);
    EXPECT(membrane_hourglass_mode(X, g0) == KERN_OK, "trial %d: not OK", trial);
    EXPECT(fabs(dot4(g0, g0) - 1) < 1e-13, "trial %d: |g|^2 = %.17g", trial, dot4(g0, g0));
    /* orthogonal to the linear fields of the element's plane (the local x, y of Xl are the
     * plane's coordinates up to a rotation in it, and the bump's z is out of it) */
    const real one[4] = {1, 1, 1, 1};
    real x[4], y[4];
    for (int a = 0; a < 4; a++) { x[a] = Xl[3 * a]; y[a] = Xl[3 * a + 1]; }
    if (trial % 3 == 0) {   /* flat: exact */
      EXPECT(fabs(dot4(g0, one)) < 1e-13 && fabs(dot4(g0, x)) < 1e-13 && fabs(dot4(g0, y)) < 1e-13,
             "trial %d: g . (1, x, y) = %.3e %.3e %.3e", trial, dot4(g0, one), dot4(g0, x), dot4(g0, y));
    } else {
      EXPECT(fabs(dot4(g0, one)) < 1e-13, "trial %d: g . 1 = %.3e", trial, dot4(g0, one));
    }
    /* a rigid motion of the element: the same g */
    real Q2[9], X2[12];
    rotation(rnd(), rnd(), rnd(), 3 * rnd(), Q2);
    for (int a = 0; a < 4; a++) {
      matvec3(Q2, X + 3 * a, X2 + 3 * a);
      X2[3 * a] += 5; X2[3 * a + 1] -= 2; X2[3 * a + 2] += 1;
    }
    EXPECT(membrane_hourglass_mode(X2, g) == KERN_OK, "trial %d moved: not OK", trial);
    EXPECT(diffnorm(4, g, g0) < 1e-12, "trial %d: a rigid motion changed g by %.3e", trial, diffnorm(4, g, g0));
    /* numbering from the second node: the same mode on the same nodes, up to sign */
    real X3[12];
    for (int a = 0; a < 4; a++)
      for (int k = 0; k < 3; k++) X3[3 * a + k] = X[3 * ((a + 1) % 4) + k];
    EXPECT(membrane_hourglass_mode(X3, g) == KERN_OK, "trial %d renumbered: not OK", trial);
    real gs[4];
    for (int a = 0; a < 4; a++) gs[a] = -g[(a + 3) % 4];
    EXPECT(diffnorm(4, gs, g0) < 1e-12, "trial %d: the numbering changed the mode by %.3e", trial, diffnorm(4, gs, g0));

    /* forces: c = 2.5, s = sqrt(c) g */
    const real c = 2.5, cv = 40.0;
    real s[4], r[12], K[144];
    for (int a = 0; a < 4; a++) s[a] = sqrt(c) * g0[a];
    if (trial % 3 == 0) {
      /* rigid rotation about the normal, translation, uniform stretch rate in the plane: 0 */
      real v[12], vl[3], w[3];
      for (int a = 0; a < 4; a++) {
        vl[0] = -0.7 * Xl[3 * a + 1] + 0.3 + 0.2 * Xl[3 * a];
        vl[1] = 0.7 * Xl[3 * a] - 0.1 - 0.4 * Xl[3 * a + 1];
        vl[2] = 0.5;
        matvec3(Q, vl, w);
        for (int k = 0; k < 3; k++) v[3 * a + k] = w[k];
      }
      memset(r, 0, sizeof r);
      membrane_hourglass_force(s, v, cv, r, NULL);
      EXPECT(norm(12, r) < 1e-13 * norm(12, v), "trial %d: linear velocity field gives |r| = %.3e", trial, norm(12, r));
    }
    /* a velocity of hourglass shape in each component: r . v = c sum_k (g . v_k)^2 */
    real v[12], amp[3] = {0.3, -1.1, 0.6};
    for (int a = 0; a < 4; a++)
      for (int k = 0; k < 3; k++) v[3 * a + k] = amp[k] * g0[a] + 0.01 * rnd();
    memset(r, 0, sizeof r);
    memset(K, 0, sizeof K);
    membrane_hourglass_force(s, v, cv, r, K);
    real pw = 0, want = 0;
    for (int i = 0; i < 12; i++) pw += r[i] * v[i];
    for (int k = 0; k < 3; k++) {
      real h = 0;
      for (int a = 0; a < 4; a++) h += g0[a] * v[3 * a + k];
      want += c * h * h;
    }
    EXPECT(pw >= 0 && fabs(pw - want) < 1e-12 * want, "trial %d: dissipation %.17g, want %.17g", trial, pw, want);
    /* K = cv dr/dv: the force at v + dv minus that at v is K dv / cv, exactly (linear) */
    real dv[12], r2[12], Kd[12];
    for (int i = 0; i < 12; i++) { dv[i] = rnd(); v[i] += dv[i]; }
    memset(r2, 0, sizeof r2);
    membrane_hourglass_force(s, v, cv, r2, NULL);
    for (int i = 0; i < 12; i++) {
      Kd[i] = 0;
      for (int j = 0; j < 12; j++) Kd[i] += K[12 * i + j] * dv[j] / cv;
      r2[i] -= r[i];
    }
    EXPECT(diffnorm(12, r2, Kd) < 1e-13 * norm(12, r2), "trial %d: K dv / cv differs from dr by %.3e", trial,
           diffnorm(12, r2, Kd) / norm(12, r2));
    /* K symmetric */
    real asym = 0;
    for (int i = 0; i < 12; i++)
      for (int j = 0; j < 12; j++) asym = fmax(asym, fabs(K[12 * i + j] - K[12 * j + i]));
    EXPECT(asym == 0, "trial %d: K not symmetric (%.3e)", trial, asym);
  }

  /* degenerate quads */
  const real line[12] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0}, point[12] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  EXPECT(membrane_hourglass_mode(line, g) == KERN_INVERTED, "collinear nodes: not KERN_INVERTED");
  EXPECT(membrane_hourglass_mode(point, g) == KERN_INVERTED, "coincident nodes: not KERN_INVERTED");

  if (nfail) { printf("t013: %d failures\n", nfail); return 1; }
  printf("t013: hourglass mode, force, dissipation and tangent: ok\n");
  return 0;
}

/* t008_mass_loads: lumped (row-sum) and consistent masses carry the same total for every type,
 * equal to rho t A (membranes, curved ones against the area), rho A L (cable), m (MASS);
 * consistent matrices are symmetric with exact flat-element integrals (T3: A/12 (1 + delta));
 * lumped masses positive (Q9 corners 1/36 of the total; M3D6, M3D8 by diagonal scaling: T6
 * corners 1/19, mid-sides 16/57, Q8 corners 3/76, mid-sides 4/19); gravity sums to total mass * g;
 * drag f = -c L/2 (v - v_air) per node and Cd = -df/dv by finite difference. */
#include "lib/kernel_util.h"

int main(void)
{
  const int *types = memb_types;
  real Q[9];
  rotation(1, 2, 3, 0.8, Q);
  const real rho = 94.25, t = 3.048e-4, g[3] = {0, 0, -9.81};
  for (int it = 0; it < ELEM_NMEMB; it++)
    for (int curved = 0; curved < 2; curved++) {
      const int type = types[it], nn = kernel_nnode(type);
      real Xl[27], X[27], m[9], mc[81], f[27];
      make_element(type, curved ? 0.3 : 0.0, curved ? 0.3 : 0.0, Q, Xl, X);
      EXPECT(mass_lumped_elem(type, X, rho, t, m) == KERN_OK && mass_consistent_elem(type, X, rho, t, mc) == KERN_OK, "rc");
      real tl = 0, tc = 0, asym = 0;
      for (int a = 0; a < nn; a++) {
        tl += m[a];
        EXPECT(m[a] > 0, "%s: lumped mass %d not positive", kernel_name(type), a);
        for (int b = 0; b < nn; b++) { tc += mc[a * nn + b]; asym += fabs(mc[a * nn + b] - mc[b * nn + a]); }
      }
      const real want = rho * t * membrane_area_elem(type, X);
      EXPECT(fabs(tl - want) < 1e-13 * want && fabs(tc - want) < 1e-13 * want, "%s: totals %.15g %.15g, want %.15g", kernel_name(type), tl, tc, want);
      EXPECT(asym == 0, "%s: consistent mass not symmetric", kernel_name(type));
      if (!curved) {
        const real A = membrane_area_elem(type, X), mt = rho * t * A;
        if (type == ELEM_M3D3) {
          for (int a = 0; a < 3; a++) for (int b = 0; b < 3; b++)
            EXPECT(fabs(mc[3 * a + b] - mt / 12 * (a == b ? 2 : 1)) < 1e-14 * mt, "T3 consistent mass entry %d %d", a, b);
          EXPECT(fabs(A - 0.5) < 1e-15, "T3 area");
        }
        if (type == ELEM_M3D4) for (int a = 0; a < 4; a++) EXPECT(fabs(m[a] - mt / 4) < 1e-14 * mt, "Q4 lumped %d", a);
        if (type == ELEM_M3D9) {
          EXPECT(fabs(m[0] - mt / 36) < 1e-14 * mt && fabs(m[4] - mt / 9) < 1e-14 * mt && fabs(m[8] - 4 * mt / 9) < 1e-14 * mt, "Q9 lumped pattern");
          EXPECT(fabs(mc[0] - 16 * mt / 900) < 1e-14 * mt, "Q9 consistent corner %.15g", mc[0] / mt);
        }
        if (type == ELEM_M3D6) {
          for (int a = 0; a < 6; a++)
            EXPECT(fabs(m[a] - mt * (a < 3 ? 1.0 / 19 : 16.0 / 57)) < 1e-14 * mt, "T6 lumped %d: %.15g", a, m[a] / mt);
          /* exact integrals: int N_a N_b = A/180 (6 corner-corner diagonal, -1 corner-corner,
           * 32 mid-mid diagonal, 16 mid-mid, 0 corner-own-edge-mid, -4 corner-opposite-mid) */
          EXPECT(fabs(mc[0] - 6 * mt / 180) < 1e-14 * mt && fabs(mc[1] + mt / 180) < 1e-14 * mt &&
                 fabs(mc[3 * 6 + 3] - 32 * mt / 180) < 1e-14 * mt && fabs(mc[3 * 6 + 4] - 16 * mt / 180) < 1e-14 * mt &&
                 fabs(mc[3]) < 1e-14 * mt && fabs(mc[4] + 4 * mt / 180) < 1e-14 * mt, "T6 consistent mass entries");
        }
        if (type == ELEM_M3D8)
          for (int a = 0; a < 8; a++)
            EXPECT(fabs(m[a] - mt * (a < 4 ? 3.0 / 76 : 4.0 / 19)) < 1e-14 * mt, "Q8 lumped %d: %.15g", a, m[a] / mt);
      }
      gravity_force_elem(nn, m, g, f);
      real fz = 0, fxy = 0;
      for (int a = 0; a < nn; a++) { fz += f[3 * a + 2]; fxy += fabs(f[3 * a]) + fabs(f[3 * a + 1]); }
      EXPECT(fabs(fz - tl * g[2]) < 1e-13 * tl * 9.81 && fxy == 0, "%s: gravity sum", kernel_name(type));
    }
  /* cable */
  const real Xc[6] = {0, 0, 0, 3, 4, 12}; /* L = 13 */
  real m[2], mc[4];
  mass_lumped_elem(ELEM_T3D2, Xc, 900, 2e-3, m); mass_consistent_elem(ELEM_T3D2, Xc, 900, 2e-3, mc);
  const real mt = 900 * 2e-3 * 13;
  EXPECT(fabs(m[0] + m[1] - mt) < 1e-12 && fabs(mc[0] + mc[1] + mc[2] + mc[3] - mt) < 1e-12 && fabs(mc[1] - mt / 6) < 1e-12, "cable mass");
  /* payload */
  real mp, mpc;
  EXPECT(mass_lumped_elem(ELEM_MASS, Xc, 0, 9785.6, &mp) == KERN_OK && mp == 9785.6, "payload lumped %g", mp);
  EXPECT(mass_consistent_elem(ELEM_MASS, Xc, 0, 9785.6, &mpc) == KERN_OK && mpc == 9785.6, "payload consistent");
  real fpay[3];
  gravity_force_elem(1, &mp, g, fpay);
  EXPECT(fpay[2] == 9785.6 * -9.81 && fpay[0] == 0, "payload gravity");
  /* drag */
  const real v[6] = {1, -2, 0.5, 3, 1, -1}, vair[3] = {0.5, 0.5, 2}, c = 0.7;
  real f[6], Cd[36], fp[6], fm[6], vp[6], Cfd[36];
  EXPECT(drag_force_elem(Xc, v, c, vair, f, Cd) == KERN_OK, "drag rc");
  for (int a = 0; a < 2; a++) for (int i = 0; i < 3; i++)
    EXPECT(fabs(f[3 * a + i] + c * 6.5 * (v[3 * a + i] - vair[i])) < 1e-12, "drag value %d %d", a, i);
  const real h = 1e-6;
  for (int q = 0; q < 6; q++) {
    memcpy(vp, v, sizeof vp); vp[q] += h; drag_force_elem(Xc, vp, c, vair, fp, NULL);
    vp[q] = v[q] - h; drag_force_elem(Xc, vp, c, vair, fm, NULL);
    for (int p = 0; p < 6; p++) Cfd[6 * p + q] = -(fp[p] - fm[p]) / (2 * h);
  }
  EXPECT(diffnorm(36, Cd, Cfd) < 1e-6 * norm(36, Cd), "drag Cd vs FD");
  const real vnan[6] = {0, NAN, 0, 0, 0, 0};
  EXPECT(drag_force_elem(Xc, vnan, c, vair, f, Cd) == KERN_NONFINITE, "drag NaN");
  return nfail ? 1 : 0;
}

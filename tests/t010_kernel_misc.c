/* t010_kernel_misc: type table (names both ways, case-insensitive; node and Gauss counts),
 * shape tables = shape formulas at the Gauss points, partition of unity, KERN_INVERTED for
 * degenerate reference elements (collinear T3, collapsed Q4/Q9) and KERN_NONFINITE for
 * NaN/Inf in X or u, for force, stress and pressure kernels. */
#include "lib/kernel_util.h"

int main(void)
{
  static const char *names[ELEM_NTYPES] = {"M3D3", "M3D4", "M3D9", "M3D6", "M3D8", "T3D2", "MASS"};
  static const int nn[ELEM_NTYPES] = {3, 4, 9, 6, 8, 2, 1}, ng[ELEM_NTYPES] = {1, 4, 9, 6, 9, 0, 0};
  for (int t = 0; t < ELEM_NTYPES; t++) {
    EXPECT(strcmp(kernel_name(t), names[t]) == 0, "name %d", t);
    EXPECT(kernel_type_from_name(names[t]) == t, "from name %s", names[t]);
    EXPECT(kernel_nnode(t) == nn[t] && kernel_ngauss(t) == ng[t], "counts %d", t);
  }
  EXPECT(kernel_type_from_name("m3d4") == ELEM_M3D4 && kernel_type_from_name("t3D2") == ELEM_T3D2, "case-insensitive");
  EXPECT(kernel_type_from_name("M3D") == -1 && kernel_type_from_name("M3D44") == -1 && kernel_type_from_name("S4R") == -1, "unknown names");
  for (int t = 0; t < ELEM_NTYPES; t++)
    EXPECT(kernel_is_membrane(t) == (t != ELEM_T3D2 && t != ELEM_MASS), "%s is_membrane", names[t]);
  for (int t = 0; t < ELEM_NMEMB; t++)
    for (int fm = 0; fm < 2; fm++) {
      const kernel_rule *R = kernel_rule_of(t, fm);
      real N[9], dx[9], de[9], wsum = 0;
      for (int g = 0; g < R->ng; g++) {
        kernel_shape_at(t, R->xi[g], R->eta[g], N, dx, de);
        real s = 0, sx = 0, se = 0;
        for (int a = 0; a < R->nn; a++) {
          EXPECT(fabs(N[a] - R->N[g * R->nn + a]) < 1e-15 && fabs(dx[a] - R->dNxi[g * R->nn + a]) < 1e-15 && fabs(de[a] - R->dNeta[g * R->nn + a]) < 1e-15, "%s table entry g %d a %d", kernel_name(t), g, a);
          s += N[a]; sx += dx[a]; se += de[a];
        }
        EXPECT(fabs(s - 1) < 1e-15 && fabs(sx) < 1e-15 && fabs(se) < 1e-15, "partition of unity");
        wsum += R->w[g];
      }
      EXPECT(fabs(wsum - (is_tri(t) ? 0.5 : 4.0)) < 1e-14, "weights");
    }
  /* each rule integrates the monomials xi^p eta^q of its degree exactly: total degree 1 (T3),
   * 2 (T3's mass rule), 4 (T6: 6 points); per direction 3 (Q4: 2x2), 5 (Q8, Q9: 3x3) */
  for (int t = 0; t < ELEM_NMEMB; t++)
    for (int fm = 0; fm < 2; fm++) {
      const kernel_rule *R = kernel_rule_of(t, fm);
      const int deg = t == ELEM_M3D3 ? (fm ? 2 : 1) : t == ELEM_M3D6 ? 4 : t == ELEM_M3D4 ? 3 : 5;
      for (int p = 0; p <= deg; p++)
        for (int q = 0; q <= deg; q++) {
          if (is_tri(t) && p + q > deg) continue;
          real v = 0, want;
          for (int g = 0; g < R->ng; g++) v += R->w[g] * pow(R->xi[g], p) * pow(R->eta[g], q);
          if (is_tri(t)) want = tgamma(p + 1) * tgamma(q + 1) / tgamma(p + q + 3);
          else want = (p % 2 ? 0 : 2.0 / (p + 1)) * (q % 2 ? 0 : 2.0 / (q + 1));
          EXPECT(fabs(v - want) < 1e-15, "%s rule %d: int xi^%d eta^%d = %.17g, want %.17g", kernel_name(t), fm, p, q, v, want);
        }
    }
  /* nodal interpolation: N_a(node b) = delta_ab */
  for (int t = 0; t < ELEM_NMEMB; t++) {
    real xi[9], eta[9], N[9], dx[9], de[9];
    node_params(t, xi, eta);
    for (int b = 0; b < kernel_nnode(t); b++) {
      kernel_shape_at(t, xi[b], eta[b], N, dx, de);
      for (int a = 0; a < kernel_nnode(t); a++) EXPECT(fabs(N[a] - (a == b)) < 1e-15, "%s N_%d(node %d)", kernel_name(t), a, b);
    }
  }
  membrane_sec s = {1000, 0.3, 0.01, 1, 1, 0, 0};
  real u[27] = {0}, r[27], K[729], f[27], E[27];
  const real Xt[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  EXPECT(membrane_force_elem(ELEM_M3D3, Xt, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collinear T3");
  EXPECT(membrane_force_elem_ref(ELEM_M3D3, Xt, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collinear T3 ref");
  EXPECT(membrane_stress_elem(ELEM_M3D3, Xt, u, &s, 0, E, NULL, NULL, NULL) == KERN_INVERTED, "collinear T3 stress");
  EXPECT(pressure_force_elem(ELEM_M3D3, Xt, u, 1.0, f, K) == KERN_INVERTED, "collinear T3 pressure");
  EXPECT(membrane_area_elem(ELEM_M3D3, Xt) == 0, "collinear area");
  real Xq[27] = {0};
  for (int a = 0; a < 9; a++) Xq[3 * a] = a % 3; /* all nodes on a line */
  EXPECT(membrane_force_elem(ELEM_M3D4, Xq, u, &s, 0, r, K, NULL) == KERN_INVERTED, "collapsed Q4");
  EXPECT(membrane_force_elem(ELEM_M3D9, Xq, u, &s, 0, r, NULL, NULL) == KERN_INVERTED, "collapsed Q9");
  EXPECT(membrane_force_elem(ELEM_M3D6, Xq, u, &s, 0, r, NULL, NULL) == KERN_INVERTED, "collapsed T6");
  EXPECT(membrane_force_elem(ELEM_M3D8, Xq, u, &s, 0, r, NULL, NULL) == KERN_INVERTED, "collapsed Q8");
  EXPECT(membrane_force_elem(ELEM_T3D2, Xq, u, &s, 0, r, NULL, NULL) != KERN_OK, "non-membrane type accepted");
  const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  real Xl[27], X[27];
  for (int t = 0; t < ELEM_NMEMB; t++) {
    make_element(t, 0.2, 0.1, I, Xl, X);
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_OK, "%s good element", kernel_name(t));
    u[4] = NAN;
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s NaN u", kernel_name(t));
    EXPECT(membrane_stress_elem(t, X, u, &s, 0, E, NULL, NULL, NULL) == KERN_NONFINITE, "%s NaN stress", kernel_name(t));
    EXPECT(pressure_force_elem(t, X, u, 1.0, f, NULL) == KERN_NONFINITE, "%s NaN pressure", kernel_name(t));
    u[4] = 0; X[5] = -INFINITY;
    EXPECT(membrane_force_elem(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s Inf X", kernel_name(t));
    EXPECT(membrane_force_elem_ref(t, X, u, &s, 0, r, K, NULL) == KERN_NONFINITE, "%s Inf X ref", kernel_name(t));
    real m[9];
    EXPECT(mass_lumped_elem(t, X, 1, 1, m) == KERN_NONFINITE, "%s Inf mass", kernel_name(t));
  }
  return nfail ? 1 : 0;
}

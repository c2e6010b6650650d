/* t006_pressure_tangent: follower pressure load stiffness Kl = -df/du equals the central finite
 * difference of f on curved (non-flat), distorted, deformed T3/Q4/Q9 patches; Kl is not
 * symmetric; f is linear in p; the force on a flat element is -p A n (sign by node order);
 * pressure_force_elem_valid (the solver's path, no reference check) gives the same bits. */
#include "lib/kernel_util.h"

int main(void)
{
  const int *types = memb_types;
  real Q[9];
  rotation(0.4, 0.1, -0.7, 0.9, Q);
  const real F[9] = {1.1, 0.2, 0.05, -0.1, 0.95, 0.1, 0.02, 0.03, 1.0};
  for (int it = 0; it < ELEM_NMEMB; it++) {
    const int type = types[it], nn = kernel_nnode(type), nd = 3 * nn;
    real Xl[27], X[27], u[27], f[27], Kl[729], Kfd[729], fp[27], fm[27], up[27];
    make_element(type, 0.3, 0.4, Q, Xl, X);
    deform(nn, F, Q, Xl, 0.02, u);
    const real p = 23.94;
    EXPECT(pressure_force_elem(type, X, u, p, f, Kl) == KERN_OK, "rc");
    const real h = 1e-6;
    for (int q = 0; q < nd; q++) {
      memcpy(up, u, sizeof(real) * nd);
      up[q] = u[q] + h; pressure_force_elem(type, X, up, p, fp, NULL);
      up[q] = u[q] - h; pressure_force_elem(type, X, up, p, fm, NULL);
      for (int r = 0; r < nd; r++) Kfd[r * nd + q] = -(fp[r] - fm[r]) / (2 * h);
    }
    {
      real fv[27], Kv[729];
      EXPECT(pressure_force_elem_valid(type, X, u, p, fv, Kv) == KERN_OK, "%s: _valid rc", kernel_name(type));
      EXPECT(memcmp(f, fv, sizeof(real) * (size_t)nd) == 0 && memcmp(Kl, Kv, sizeof(real) * (size_t)(nd * nd)) == 0,
             "%s: _valid gives other bits", kernel_name(type));
      pressure_force_elem_valid(type, X, u, p, fv, NULL);
      EXPECT(memcmp(f, fv, sizeof(real) * (size_t)nd) == 0, "%s: _valid force-only gives other bits", kernel_name(type));
    }
    const real err = diffnorm(nd * nd, Kl, Kfd) / norm(nd * nd, Kl);
    EXPECT(err < 1e-6, "%s: |Kl - Kfd|/|Kl| = %.3e", kernel_name(type), err);
    real asym = 0;
    for (int a = 0; a < nd; a++) for (int b = 0; b < nd; b++) asym += fabs(Kl[a * nd + b] - Kl[b * nd + a]);
    EXPECT(asym > 1e-3 * norm(nd * nd, Kl), "%s: Kl unexpectedly symmetric", kernel_name(type));
    real f2[27];
    pressure_force_elem(type, X, u, 2 * p, f2, NULL);
    for (int i = 0; i < nd; i++) EXPECT(fabs(f2[i] - 2 * f[i]) < 1e-12 * norm(nd, f), "%s: f not linear in p", kernel_name(type));
    /* flat undeformed element in the xy plane: total force = -p A e_z */
    const real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    make_element(type, 0.3, 0.0, I, Xl, X);
    memset(u, 0, sizeof u);
    pressure_force_elem(type, X, u, p, f, NULL);
    real tot[3] = {0, 0, 0};
    for (int a = 0; a < nn; a++) for (int i = 0; i < 3; i++) tot[i] += f[3 * a + i];
    const real A = membrane_area_elem(type, X);
    EXPECT(fabs(tot[0]) + fabs(tot[1]) < 1e-12 * p && fabs(tot[2] + p * A) < 1e-12 * p * A, "%s: total %.6g %.6g %.6g, want 0 0 %.6g", kernel_name(type), tot[0], tot[1], tot[2], -p * A);
  }
  return nfail ? 1 : 0;
}

/* t012: the damping stress of *DAMPING, BETA= (Kelvin-Voigt, docs/THEORY.md) in the membrane
 * and cable kernels: no damping (beta 0 or no velocities) gives the undamped kernel's bits; the
 * dissipated power r.v equals beta D_el(dE/dt):(dE/dt) over the element for a uniform stretch
 * rate; the cable's damping force is E A beta (dEg/dt) l/L, taut or slack; and the tangent with
 * v = v0 + cv (u - u0) matches central finite differences in taut, wrinkled and slack states
 * (the left-out term is O(|grad v| / cv), negligible for the small v used here). */
#include "lib/kernel_util.h"

#define NMAX KERN_MAX_DOF

/* r(u + h dir, v + cv h dir) */
static void memb_eval(int type, const real *geo, const real *u, const real *v, const real *dir, real h,
                      real cv, const membrane_sec *s, real *r, real *K)
{
  const int nd = 3 * kernel_nnode(type);
  real uh[NMAX], vh[NMAX];
  for (int i = 0; i < nd; i++) { uh[i] = u[i] + h * dir[i]; vh[i] = v[i] + cv * h * dir[i]; }
  const kern_rate rt = {vh, cv};
  membrane_force_elem_rate(type, geo, uh, &rt, s, 0.0, r, K, NULL);
}

static void membranes(void)
{
  /* taut (biaxial stretch), wrinkled (uniaxial), slack (compression) */
  const real Fds[3][9] = {{1.02, 0.003, 0, 0.001, 1.015, 0, 0, 0, 1},
                          {1.03, 0.002, 0, 0.001, 0.995, 0, 0, 0, 1},
                          {0.98, 0.001, 0, 0.002, 0.97, 0, 0, 0, 1}};
  for (int ti = 0; ti < ELEM_NMEMB; ti++) {
    const int type = memb_types[ti], nn = kernel_nnode(type), nd = 3 * nn;
    real Q[9], Xl[NMAX], X[NMAX], geo[KERN_MAX_GP * (2 * KERN_MAX_NODES + 7)];
    rotation(0.3, -0.5, 0.8, 0.7, Q);
    make_element(type, 0.5, 0.2, Q, Xl, X);
    EXPECT(membrane_geom_elem(type, X, geo) == KERN_OK, "%s: geometry", kernel_name(type));
    for (int si = 0; si < 3; si++) {
      real u[NMAX], v[NMAX], dir[NMAX];
      deform(nn, Fds[si], Q, Xl, 1e-4, u);
      for (int i = 0; i < nd; i++) { v[i] = 1e-6 * rnd(); dir[i] = rnd(); }
      const real cv = 50.0;
      membrane_sec s0 = {2000.0, 0.3, 0.01, 1.0, 1, 0, 0}, s1 = s0;
      s1.beta = 1e-2;
      /* no damping: the undamped bits */
      real r0[NMAX], K0[NMAX * NMAX], r1[NMAX], K1[NMAX * NMAX];
      const kern_rate rt = {v, cv};
      membrane_force_elem_geo(type, geo, u, &s0, 0.0, r0, K0, NULL);
      membrane_force_elem_rate(type, geo, u, &rt, &s0, 0.0, r1, K1, NULL);
      EXPECT(!memcmp(r0, r1, sizeof(real) * nd) && !memcmp(K0, K1, sizeof(real) * nd * nd),
             "%s state %d: beta 0 changed the bits", kernel_name(type), si);
      membrane_force_elem_rate(type, geo, u, NULL, &s1, 0.0, r1, K1, NULL);
      EXPECT(!memcmp(r0, r1, sizeof(real) * nd) && !memcmp(K0, K1, sizeof(real) * nd * nd),
             "%s state %d: no velocities changed the bits", kernel_name(type), si);
      /* tangent against central differences */
      real K[NMAX * NMAX], rp[NMAX], rm[NMAX], Kd[NMAX];
      memb_eval(type, geo, u, v, dir, 0.0, cv, &s1, r1, K);
      const real h = 1e-6;
      memb_eval(type, geo, u, v, dir, h, cv, &s1, rp, NULL);
      memb_eval(type, geo, u, v, dir, -h, cv, &s1, rm, NULL);
      real fd[NMAX];
      for (int i = 0; i < nd; i++) {
        fd[i] = (rp[i] - rm[i]) / (2 * h);
        Kd[i] = 0;
        for (int j = 0; j < nd; j++) Kd[i] += K[i * nd + j] * dir[j];
      }
      const real err = diffnorm(nd, fd, Kd) / norm(nd, fd);
      EXPECT(err < 1e-5, "%s state %d: tangent vs differences %.3e", kernel_name(type), si, err);
    }
    /* analytic: flat, unrotated, u = 0, v = (rate x, 0, 0): S_d = beta c (rate, nu rate, 0),
     * dissipated power r.v = beta c rate^2 t A */
    real I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    make_element(type, 0.0, 0.0, I, Xl, X);
    membrane_geom_elem(type, X, geo);
    const real rate = 3.0;
    real u[NMAX] = {0}, v[NMAX], r[NMAX];
    for (int a = 0; a < nn; a++) { v[3 * a] = rate * X[3 * a]; v[3 * a + 1] = 0; v[3 * a + 2] = 0; }
    membrane_sec s = {2000.0, 0.3, 0.01, 1.0, 1, 0.02, 0};
    const kern_rate rt = {v, 0.0};
    membrane_force_elem_rate(type, geo, u, &rt, &s, 0.0, r, NULL, NULL);
    real pw = 0;
    for (int i = 0; i < nd; i++) pw += r[i] * v[i];
    const real A = membrane_area_elem(type, X), c = s.E / (1 - s.nu * s.nu);
    const real want = s.beta * c * rate * rate * s.t * A;
    EXPECT(fabs(pw - want) <= 1e-12 * want, "%s: dissipated power %.15g, want %.15g", kernel_name(type), pw, want);
  }
}

static void cables(void)
{
  const cable_sec s = {1e6, 1e-4, 1.0, 1, 0.01};
  const real X[6] = {0, 0, 0, 2, 0, 0};
  const real EA = s.E * s.A, L = 2.0;
  /* taut at zero strain (u = 0) and slack (shortened by 0.1), stretching at w */
  for (int sl = 0; sl < 2; sl++) {
    const real w = 0.4;
    real u[6] = {0, 0, 0, sl ? -0.1 : 0, 0, 0}, v[6] = {0, 0, 0, w, 0, 0}, r[6];
    const kern_rate rt = {v, 0.0};
    int slack = -1;
    cable_force_elem_rate(X, u, &rt, &s, r, NULL, &slack);
    const real l = L + u[3], Egdot = l * w / (L * L), want = EA * s.beta * Egdot * l / L;
    EXPECT(slack == sl, "cable: slack flag %d, want %d", slack, sl);
    EXPECT(fabs(r[3] - want) <= 1e-12 * want && r[0] == -r[3] && r[1] == 0 && r[4] == 0,
           "cable %s: damping force %.15g, want %.15g", sl ? "slack" : "taut", r[3], want);
  }
  /* tangent, taut and slack, random direction */
  for (int sl = 0; sl < 2; sl++) {
    real u[6], v[6], dir[6], K[36], rp[6], rm[6], r0[6];
    const real Xr[6] = {0.1, -0.2, 0.3, 1.4, 0.7, -0.5};
    for (int i = 0; i < 6; i++) { u[i] = 0; v[i] = 1e-6 * rnd(); dir[i] = rnd(); }
    for (int i = 0; i < 3; i++) { u[3 + i] = (sl ? -0.05 : 0.03) * (Xr[3 + i] - Xr[i]); }
    const real cv = 50.0, h = 1e-6;
    kern_rate rt = {v, cv};
    cable_force_elem_rate(Xr, u, &rt, &s, r0, K, NULL);
    real uh[6], vh[6];
    for (int sg = -1; sg <= 1; sg += 2) {
      for (int i = 0; i < 6; i++) { uh[i] = u[i] + sg * h * dir[i]; vh[i] = v[i] + sg * cv * h * dir[i]; }
      kern_rate rh = {vh, cv};
      cable_force_elem_rate(Xr, uh, &rh, &s, sg > 0 ? rp : rm, NULL, NULL);
    }
    real fd[6], Kd[6];
    for (int i = 0; i < 6; i++) {
      fd[i] = (rp[i] - rm[i]) / (2 * h);
      Kd[i] = 0;
      for (int j = 0; j < 6; j++) Kd[i] += K[6 * i + j] * dir[j];
    }
    const real err = diffnorm(6, fd, Kd) / norm(6, fd);
    EXPECT(err < 1e-6, "cable %s: tangent vs differences %.3e", sl ? "slack" : "taut", err);
    /* beta 0 or no velocities: the undamped bits */
    real ra[6], Ka[36], rb[6], Kb[36];
    cable_sec s0 = s;
    s0.beta = 0;
    cable_force_elem(Xr, u, &s, ra, Ka, NULL);
    cable_force_elem_rate(Xr, u, &rt, &s0, rb, Kb, NULL);
    EXPECT(!memcmp(ra, rb, sizeof ra) && !memcmp(Ka, Kb, sizeof Ka), "cable %s: beta 0 changed the bits", sl ? "slack" : "taut");
  }
}

int main(void)
{
  membranes();
  cables();
  if (nfail) { printf("t012: %d failures\n", nfail); return 1; }
  printf("t012: damping stress, dissipation, cable force and tangents: ok\n");
  return 0;
}

/* NP: 1 2 3 */
/* t361_amg_gmres: on an airbag-like system (24x24 M3D4 patch, E t = 6300 N/m in plane,
 * 4 N/m per dof of inertia on the diagonal, the airbag's six constraints, a smooth
 * right-hand side) GMRES(30) with amg_apply (BoomerAMG, nodal and unknown-based
 * coarsening) converges to 1e-8 in at most 40 iterations and at least 5 times fewer than
 * with Jacobi, to the same solution (1e-5 relative, max norm), serial and on 2 and 3
 * ranks. The reuse rule: a fresh hierarchy wants no rebuild, a lagged one that needs
 * twice the iterations does. */
#include "lib/amg_util.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  amg_library_init();
  const double L = 0.3048;
  patch_spec s = {24, 24, L, 2.07e8, 0.3, 3.048e-5, 0, 0, 1e-3, 0};
  patch p;
  patch_create(MPI_COMM_WORLD, &s, &p);
  int h = s.nx / 2;
  patch_fix(&p, patch_node(&s, h, 0), 0); patch_fix(&p, patch_node(&s, h, 0), 2);
  patch_fix(&p, patch_node(&s, h, s.ny), 0); patch_fix(&p, patch_node(&s, h, s.ny), 2);
  patch_fix(&p, patch_node(&s, s.nx, h), 1); patch_fix(&p, patch_node(&s, s.nx, h), 2);
  for (lidx i = 0; i < p.n; i++) p.Dg[i] = 4.0;
  patch_jacobi_setup(&p);

  lidx n = p.n;
  real *b = malloc(sizeof(real) * (n + 1)), *xj = malloc(sizeof(real) * (n + 1)),
       *xa = malloc(sizeof(real) * (n + 1)), *df = malloc(sizeof(real) * (n + 1));
  for (lidx l = 0; l < p.d->nown; l++) {
    const real *X = p.d->X + 3 * l;
    real sx = sin(M_PI * X[0] / L), cy = cos(M_PI * X[1] / L);
    b[3 * l] = sx * cy;
    b[3 * l + 1] = 0.5 * cy * cy;
    b[3 * l + 2] = 0.01 * sx * sin(M_PI * X[1] / L);
  }
  for (lidx i = 0; i < n; i++) if (p.fixed[i]) b[i] = 0.0;

  gmres_result rj = patch_solve(&p, patch_jacobi, &p, b, xj, 1e-8, 30, 20000);
  if (rj.reason != GMRES_CONVERGED) FAIL("Jacobi: %s after %d", gmres_reason_name(rj.reason), rj.iterations);
  real xn = patch_max_abs(p.comm, xj, n);

  amg *a;
  if (amg_create(p.comm, p.d, &a)) FAIL("amg_create: %s", ps_errmsg());
  if (amg_assemble(a, p.Dg, p.fixed)) FAIL("amg_assemble: %s", ps_errmsg());
  for (int co = 0; co < 2; co++) {
    amg_opts o;
    amg_opts_default(&o);
    o.coarsen = co == 0 ? AMG_COARSEN_NODAL : AMG_COARSEN_UNKNOWN;
    amg_set_opts(a, &o);
    if (!amg_should_rebuild(a, -1) && co == 0) FAIL("no hierarchy yet, but no rebuild asked");
    if (amg_setup(a)) FAIL("amg_setup: %s", ps_errmsg());
    gmres_result ra = patch_solve(&p, amg_apply, a, b, xa, 1e-8, 30, 2000);
    const char *nm = co == 0 ? "nodal" : "unknown";
    if (ra.reason != GMRES_CONVERGED) FAIL("AMG %s: %s after %d", nm, gmres_reason_name(ra.reason), ra.iterations);
    if (ra.iterations > 40 || 5 * ra.iterations > rj.iterations)
      FAIL("AMG %s: %d iterations, Jacobi %d (want <= 40 and 5x fewer)", nm, ra.iterations, rj.iterations);
    for (lidx i = 0; i < n; i++) df[i] = xa[i] - xj[i];
    real e = patch_max_abs(p.comm, df, n);
    if (!(e <= 1e-5 * xn)) FAIL("AMG %s: |x_amg - x_jacobi| = %.3e, |x| = %.3e", nm, e, xn);
    /* reuse rule: the first count is the baseline; twice it (+5) asks for a rebuild */
    if (amg_should_rebuild(a, ra.iterations)) FAIL("fresh hierarchy: rebuild asked");
    if (amg_should_rebuild(a, ra.iterations + 1)) FAIL("one more iteration: rebuild asked");
    int big = 2 * ra.iterations > ra.iterations + 5 ? 2 * ra.iterations + 1 : ra.iterations + 6;
    if (!amg_should_rebuild(a, big)) FAIL("%d iterations after a baseline of %d: no rebuild", big, ra.iterations);
  }
  amg_stats st;
  amg_get_stats(a, &st);
  if (st.setups != 2) FAIL("%d set-ups counted, 2 done", st.setups);
  amg_destroy(&a);
  free(b); free(xj); free(xa); free(df);
  patch_destroy(&p);
  amg_library_finalize();
  MPI_Finalize();
  return 0;
}

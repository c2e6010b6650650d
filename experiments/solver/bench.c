/* bench.c: Jacobi-GMRES against BoomerAMG-GMRES on the airbag proxy (experiments/solver).
 *
 * The proxy: one n x n M3D4 sheet of the study's airbag (side 1 ft, E t = 6300 N/m in
 * plane, nu = 0.3), stretched 1e-3 and waved out of plane, the airbag's six constraints,
 * 4 N/m per dof of inertia on the diagonal (M / (beta dt^2) at dt = 1e-4 s), a smooth
 * right-hand side. For each preconditioner: GMRES(30) iterations and seconds to reach
 * 1e-3, 1e-6 and 1e-8 relative residual; for AMG also the set-up seconds, one V-cycle,
 * and a lagged hierarchy (built from the unstretched flat sheet, used on the stretched
 * waved one). Times are the max over ranks of MPI_Wtime differences.
 *   bench [--n 50] [--reps 3]    (mpirun -np P for P ranks)
 * Prints a table; rank 0 also prints CSV lines starting with "csv,". */
#include "lib/amg_util.h"
#include "timing.h"

static double tmax(MPI_Comm c, double t)
{
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, c);
  return t;
}

typedef struct { int its[3]; double sec[3]; } solve_row;

static const real tols[3] = {1e-3, 1e-6, 1e-8};

static solve_row solve3(patch *p, void (*pc)(void *, const real *, real *), void *ctx,
                        const real *b, real *x, int reps)
{
  solve_row r;
  for (int k = 0; k < 3; k++) {
    double best = 1e30;
    for (int q = 0; q < reps; q++) {
      MPI_Barrier(p->comm);
      double t0 = MPI_Wtime();
      gmres_result g = patch_solve(p, pc, ctx, b, x, tols[k], 30, 20000);
      double t = tmax(p->comm, MPI_Wtime() - t0);
      if (t < best) best = t;
      r.its[k] = g.reason == GMRES_CONVERGED ? g.iterations : -g.iterations;
    }
    r.sec[k] = best;
  }
  return r;
}

static void print_row(int rank, int np, const char *name, const solve_row *r, double setup, double vcyc)
{
  if (rank) return;
  printf("%-22s %6d %6d %6d   %8.4f %8.4f %8.4f   %8.4f %9.6f\n", name, r->its[0], r->its[1], r->its[2],
         r->sec[0], r->sec[1], r->sec[2], setup, vcyc);
  printf("csv,%d,%s,%d,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f\n", np, name, r->its[0], r->its[1], r->its[2],
         r->sec[0], r->sec[1], r->sec[2], setup, vcyc);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  amg_library_init();
  int nel = 50, reps = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!strcmp(argv[i], "--n")) nel = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--reps")) reps = atoi(argv[i + 1]);
  }
  const double L = 0.3048;
  patch_spec s = {nel, nel, L, 2.07e8, 0.3, 3.048e-5, 0, 0, 1e-3, 2e-3};
  patch p;
  patch_create(MPI_COMM_WORLD, &s, &p);
  int h = nel / 2;
  patch_fix(&p, patch_node(&s, h, 0), 0); patch_fix(&p, patch_node(&s, h, 0), 2);
  patch_fix(&p, patch_node(&s, h, nel), 0); patch_fix(&p, patch_node(&s, h, nel), 2);
  patch_fix(&p, patch_node(&s, nel, h), 1); patch_fix(&p, patch_node(&s, nel, h), 2);
  for (lidx i = 0; i < p.n; i++) p.Dg[i] = 4.0;
  lidx n = p.n;
  real *b = malloc(sizeof(real) * (n + 1)), *x = malloc(sizeof(real) * (n + 1)),
       *y = malloc(sizeof(real) * (n + 1));
  for (lidx l = 0; l < p.d->nown; l++) {
    const real *X = p.d->X + 3 * l;
    real sx = sin(M_PI * X[0] / L), cy = cos(M_PI * X[1] / L);
    b[3 * l] = sx * cy;
    b[3 * l + 1] = 0.5 * cy * cy;
    b[3 * l + 2] = 0.01 * sx * sin(M_PI * X[1] / L);
  }
  for (lidx i = 0; i < n; i++) if (p.fixed[i]) b[i] = 0.0;
  if (p.rank == 0) {
    printf("airbag proxy: %dx%d M3D4, %lld equations, %d ranks, E t = %.0f N/m, diagonal 4 N/m, GMRES(30)\n",
           nel, nel, 3LL * (long long)p.m.nnode, p.nranks, s.E * s.thick);
    printf("%-22s %6s %6s %6s   %8s %8s %8s   %8s %9s\n", "preconditioner", "1e-3", "1e-6", "1e-8",
           "s@1e-3", "s@1e-6", "s@1e-8", "setup s", "V-cycle s");
  }

  patch_jacobi_setup(&p);
  solve_row rj = solve3(&p, patch_jacobi, &p, b, x, 1);
  print_row(p.rank, p.nranks, "jacobi", &rj, 0.0, 0.0);

  amg *a;
  if (amg_create(p.comm, p.d, &a)) FAIL("amg_create: %s", ps_errmsg());
  MPI_Barrier(p.comm);
  double t0 = MPI_Wtime();
  amg_assemble(a, p.Dg, p.fixed);
  double tasm = tmax(p.comm, MPI_Wtime() - t0);
  /* products: element by element vs assembled CSR */
  double tebe = 1e30, tcsr = 1e30;
  for (int q = 0; q < 20; q++) {
    t0 = MPI_Wtime(); patch_apply(&p, b, y); tebe = fmin(tebe, tmax(p.comm, MPI_Wtime() - t0));
    t0 = MPI_Wtime(); amg_matvec(a, b, x); tcsr = fmin(tcsr, tmax(p.comm, MPI_Wtime() - t0));
  }

  struct { const char *name; int coarsen, norm; real strong; int relax; } cfg[] = {
      {"amg nodal(4) s=0.5", AMG_COARSEN_NODAL, 4, 0.5, 8},
      {"amg nodal(1) s=0.5", AMG_COARSEN_NODAL, 1, 0.5, 8},
      {"amg unknown s=0.5", AMG_COARSEN_UNKNOWN, 0, 0.5, 8},
      {"amg unknown s=0.25", AMG_COARSEN_UNKNOWN, 0, 0.25, 8},
      {"amg nodal(4) s=0.25", AMG_COARSEN_NODAL, 4, 0.25, 8},
      {"amg unknown relax=6", AMG_COARSEN_UNKNOWN, 0, 0.5, 6},
      {"amg unknown relax=18", AMG_COARSEN_UNKNOWN, 0, 0.5, 18},
  };
  for (size_t c = 0; c < sizeof cfg / sizeof cfg[0]; c++) {
    amg_opts o;
    amg_opts_default(&o);
    o.coarsen = cfg[c].coarsen;
    if (cfg[c].norm) o.nodal_norm = cfg[c].norm;
    o.strong = cfg[c].strong;
    o.relax = cfg[c].relax;
    amg_set_opts(a, &o);
    double tset = 1e30;
    for (int q = 0; q < reps; q++) {
      MPI_Barrier(p.comm);
      t0 = MPI_Wtime();
      if (amg_setup(a)) FAIL("amg_setup: %s", ps_errmsg());
      tset = fmin(tset, tmax(p.comm, MPI_Wtime() - t0));
    }
    double tv = 1e30;
    for (int q = 0; q < 10; q++) {
      MPI_Barrier(p.comm);
      t0 = MPI_Wtime(); amg_apply(a, b, y); tv = fmin(tv, tmax(p.comm, MPI_Wtime() - t0));
    }
    solve_row ra = solve3(&p, amg_apply, a, b, x, reps);
    print_row(p.rank, p.nranks, cfg[c].name, &ra, tset, tv);
  }

  /* lagged hierarchies: built at a scaled state (0: the flat unstretched sheet; 0.9: a
   * nearby iterate), used on the stretched waved one */
  {
    amg_opts o;
    amg_opts_default(&o);
    amg_set_opts(a, &o);
    real *u1 = malloc(sizeof(real) * (p.nl + 1));
    memcpy(u1, p.u, sizeof(real) * p.nl);
    const real scale[2] = {0.0, 0.9};
    for (int k = 0; k < 2; k++) {
      for (lidx i = 0; i < p.nl; i++) p.u[i] = scale[k] * u1[i];
      ebe_force_for_elems(p.e, p.u, p.v, 1.0, 0.0, 1, p.F);
      amg_assemble(a, p.Dg, p.fixed);
      amg_setup(a);
      ebe_force_for_elems(p.e, u1, p.v, 1.0, 0.0, 1, p.F);
      amg_assemble(a, p.Dg, p.fixed);
      solve_row rl = solve3(&p, amg_apply, a, b, x, 1);
      char nm[64];
      snprintf(nm, sizeof nm, "lagged %s from %.1f u", o.coarsen == AMG_COARSEN_NODAL ? "nodal" : "unknown",
               scale[k]);
      print_row(p.rank, p.nranks, nm, &rl, 0.0, 0.0);
    }
    memcpy(p.u, u1, sizeof(real) * p.nl);
    free(u1);
  }
  if (p.rank == 0) {
    printf("assembly (amg_assemble) %.5f s; product: element-by-element %.6f s, CSR %.6f s\n",
           tasm, tebe, tcsr);
    printf("csv,%d,products,%.6f,%.6f,%.6f\n", p.nranks, tasm, tebe, tcsr);
  }
  amg_destroy(&a);
  free(b); free(x); free(y);
  patch_destroy(&p);
  amg_library_finalize();
  MPI_Finalize();
  return 0;
}

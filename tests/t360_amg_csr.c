/* NP: 1 2 3 */
/* t360_amg_csr: the assembled CSR of K_eff (amg_assemble) times a vector equals the
 * element-by-element product of operator.c (localize, ebe_apply, globalize, + Dg, Dirichlet
 * rows identity and columns zeroed) to 1e-12 relative, on a stretched, waved membrane
 * patch with cables, serial and split over the ranks; again after a re-assembly with
 * other fixed dofs and another diagonal (the values are refreshed, not accumulated).
 * The global equation and nonzero counts do not depend on the rank count. */
#include "lib/amg_util.h"

static void check_product(patch *p, amg *a, const char *what)
{
  real *x = malloc(sizeof(real) * (p->n + 1)), *ye = malloc(sizeof(real) * (p->n + 1)),
       *ya = malloc(sizeof(real) * (p->n + 1)), *df = malloc(sizeof(real) * (p->n + 1));
  for (lidx l = 0; l < p->d->nown; l++)
    for (int c = 0; c < 3; c++) x[3 * l + c] = sin(0.37 * (real)p->d->gnode[l] + 1.3 * c) + 0.1 * c;
  patch_apply(p, x, ye);
  if (amg_matvec(a, x, ya)) FAIL("amg_matvec: %s", ps_errmsg());
  for (lidx i = 0; i < p->n; i++) df[i] = ya[i] - ye[i];
  real e = patch_max_abs(p->comm, df, p->n), s = patch_max_abs(p->comm, ye, p->n);
  if (!(e <= 1e-12 * s))
    FAIL("%s on %d ranks: |CSR x - EBE x| = %.3e, |EBE x| = %.3e", what, p->nranks, e, s);
  for (lidx i = 0; i < p->n; i++)
    if (p->fixed[i] && ya[i] != x[i]) FAIL("%s: fixed row %d not identity", what, (int)i);
  free(x); free(ye); free(ya); free(df);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  amg_library_init();
  patch_spec s = {9, 7, 0.3, 2.0e8, 0.3, 3.0e-5, 3, 2.0e4, 2e-3, 5e-3};
  patch p;
  patch_create(MPI_COMM_WORLD, &s, &p);
  amg *a;
  if (amg_create(MPI_COMM_WORLD, p.d, &a)) FAIL("amg_create: %s", ps_errmsg());

  patch_standard_setup(&p, &s);
  if (amg_assemble(a, p.Dg, p.fixed)) FAIL("amg_assemble: %s", ps_errmsg());
  check_product(&p, a, "first assembly");

  /* other Dirichlet set and diagonal: the values must be refreshed, not accumulated */
  memset(p.fixed, 0, (size_t)p.n);
  patch_fix(&p, patch_node(&s, s.nx, s.ny), 0);
  patch_fix(&p, patch_node(&s, s.nx / 2, s.ny / 2), 2);
  for (lidx i = 0; i < p.n; i++) p.Dg[i] = 2.0;
  if (amg_assemble(a, p.Dg, p.fixed)) FAIL("amg_assemble: %s", ps_errmsg());
  check_product(&p, a, "re-assembly");
  if (amg_assemble(a, NULL, NULL)) FAIL("amg_assemble: %s", ps_errmsg());
  memset(p.fixed, 0, (size_t)p.n);
  memset(p.Dg, 0, (size_t)p.n * sizeof(real));
  check_product(&p, a, "no Dirichlet, no diagonal");

  amg_stats st;
  amg_get_stats(a, &st);
  long long ndof = 3 * p.m.nnode;
  if (st.rows != ndof) FAIL("%lld global rows, model has %lld dofs", st.rows, ndof);
  /* node-graph nonzeros of the patch: each node couples to its element neighbours */
  long long nb = 0;
  for (int j = 0; j <= s.ny; j++)
    for (int i = 0; i <= s.nx; i++) {
      int wx = 1 + (i > 0) + (i < s.nx), wy = 1 + (j > 0) + (j < s.ny);
      nb += (long long)wx * wy;
    }
  nb += 3LL * s.ncable;  /* each cable: two off-diagonal blocks and the end node's diagonal */
  if (st.nnz != 9 * nb) FAIL("%lld nonzeros, expected %lld", st.nnz, 9 * nb);

  amg_destroy(&a);
  if (a) FAIL("amg_destroy did not null the handle");
  patch_destroy(&p);
  amg_library_finalize();
  MPI_Finalize();
  return 0;
}

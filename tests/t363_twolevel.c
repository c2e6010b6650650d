/* NP: 1 2 3 */
/* t363_twolevel: the coarse space of the two-level preconditioner (coarse.c) on a
 * stretched, waved membrane patch with cables, serial and split over the ranks.
 *  - the basis is orthonormal: P^T P = I (restrict of prolong), and zero at fixed dofs;
 *  - the Galerkin matrix built element by element equals P^T A P probed column by column
 *    with the operator GMRES uses (to 1e-10 of its largest entry), so ghosts, other ranks'
 *    elements, Dg and the fixed rows are all in it;
 *  - the correction is exact on the coarse space: P A_c^-1 P^T (A P v) = P v (1e-9);
 *  - with translations and rotations, the span holds every rigid translation of the free
 *    dofs (P P^T t = t for a translation t zeroed at fixed dofs);
 *  - block Jacobi + coarse correction preconditions GMRES to the same solution as block
 *    Jacobi alone, in fewer iterations, on a 40 x 40 patch whose stiffness dominates Dg;
 *  - a fully fixed aggregate drops its modes instead of making A_c singular. */
#include "lib/amg_util.h"
#include "coarse.h"
#include "precond.h"

typedef struct { ebe_precond *bj; coarse *cs; } two_ctx;

static void pc_bj(void *ctx, const real *x, real *y) { ebe_precond_apply(((two_ctx *)ctx)->bj, x, y); }
static void pc_two(void *ctx, const real *x, real *y)
{
  two_ctx *t = ctx;
  ebe_precond_apply(t->bj, x, y);
  coarse_correct(t->cs, x, y);
}

static real rel_coarse_error(patch *p, coarse *c)
{
  const int nc = c->nc;
  real *v = calloc((size_t)nc + 1, sizeof(real)), *w = calloc((size_t)nc + 1, sizeof(real));
  real *x = calloc((size_t)p->n + 1, sizeof(real)), *y = calloc((size_t)p->n + 1, sizeof(real));
  real big = 0, worst = 0, orth = 0;
  for (int i = 0; i < nc * nc; i++) big = fmax(big, fabs(c->A[i]));
  for (int j = 0; j < nc; j++) {
    memset(v, 0, (size_t)nc * sizeof(real));
    v[j] = 1.0;
    memset(x, 0, (size_t)p->n * sizeof(real));
    coarse_prolong(c, v, x);
    for (lidx i = 0; i < p->n; i++)
      if (p->fixed[i] && x[i] != 0.0) FAIL("basis nonzero at a fixed dof");
    coarse_restrict(c, x, w);   /* P^T P e_j = e_j */
    for (int i = 0; i < nc; i++) orth = fmax(orth, fabs(w[i] - (i == j)));
    patch_apply(p, x, y);
    coarse_restrict(c, y, w);   /* column j of P^T A P */
    for (int i = 0; i < nc; i++) worst = fmax(worst, fabs(w[i] - c->A[(size_t)i * nc + j]));
  }
  if (!(orth <= 1e-12)) FAIL("P^T P differs from I by %.3e", orth);
  free(v); free(w); free(x); free(y);
  return worst / big;
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  patch_spec s = {12, 10, 0.3, 2.0e8, 0.3, 3.0e-5, 3, 2.0e4, 2e-3, 5e-3};
  patch p;
  patch_create(MPI_COMM_WORLD, &s, &p);
  patch_standard_setup(&p, &s);
  coarse *c = NULL;
  if (coarse_create(p.d, 12, 6, &c)) FAIL("coarse_create: %s", ps_errmsg());
  coarse_setup(c, p.u, p.Dg, p.fixed);
  if (!c->ok) FAIL("A_c singular on a patch with mass");
  if (c->nc < 6 * 4) FAIL("only %d coarse dofs for %d nodes / 12", c->nc, (int)p.m.nnode);
  real gal = rel_coarse_error(&p, c);
  if (!(gal <= 1e-10)) FAIL("A_c differs from P^T A P by %.3e of its largest entry", gal);

  /* exact on the coarse space */
  real *v = calloc((size_t)c->nc + 1, sizeof(real));
  real *x = calloc((size_t)p.n + 1, sizeof(real)), *y = calloc((size_t)p.n + 1, sizeof(real)),
       *z = calloc((size_t)p.n + 1, sizeof(real));
  for (int j = 0; j < c->nc; j++) v[j] = cos(0.7 * j + 0.3);
  coarse_prolong(c, v, x);
  patch_apply(&p, x, y);
  coarse_correct(c, y, z);
  for (lidx i = 0; i < p.n; i++) z[i] -= x[i];
  real ex = patch_max_abs(p.comm, z, p.n) / patch_max_abs(p.comm, x, p.n);
  if (!(ex <= 1e-9)) FAIL("P A_c^-1 P^T A P v differs from P v by %.3e", ex);

  /* rigid translations are in the span */
  for (int dir = 0; dir < 3; dir++) {
    for (lidx i = 0; i < p.n; i++) x[i] = (i % 3 == (lidx)dir && !p.fixed[i]) ? 1.0 : 0.0;
    coarse_restrict(c, x, v);
    memset(y, 0, (size_t)p.n * sizeof(real));
    coarse_prolong(c, v, y);
    for (lidx i = 0; i < p.n; i++) y[i] -= x[i];
    real tr = patch_max_abs(p.comm, y, p.n);
    if (!(tr <= 1e-12)) FAIL("translation %d not in the coarse span (%.3e)", dir, tr);
  }
  free(v); free(x); free(y); free(z);
  coarse_destroy(&c);
  patch_destroy(&p);

  /* a fully fixed aggregate: fix every node of the first aggregate of rank 0 */
  patch_create(MPI_COMM_WORLD, &s, &p);
  patch_standard_setup(&p, &s);
  if (coarse_create(p.d, 12, 6, &c)) FAIL("coarse_create: %s", ps_errmsg());
  if (p.rank == 0 && c->nagg > 0)
    for (lidx k = c->agg_ptr[0]; k < c->agg_ptr[1]; k++)
      for (int q = 0; q < 3; q++) p.fixed[3 * c->agg_node[k] + q] = 1;
  coarse_setup(c, p.u, p.Dg, p.fixed);
  if (!c->ok) FAIL("a fully fixed aggregate made A_c singular");
  if (p.rank == 0 && c->nagg > 0 && c->ncol[c->agg_node[c->agg_ptr[0]]] != 0)
    FAIL("fully fixed aggregate kept %d modes", c->ncol[c->agg_node[c->agg_ptr[0]]]);
  gal = rel_coarse_error(&p, c);
  if (!(gal <= 1e-10)) FAIL("with a fixed aggregate, A_c differs from P^T A P by %.3e", gal);
  coarse_destroy(&c);
  patch_destroy(&p);

  /* GMRES on a larger, stiffer patch: same solution, fewer iterations */
  patch_spec big = {40, 40, 0.5, 2.0e8, 0.3, 3.0e-5, 0, 0.0, 2e-3, 5e-3};
  patch_create(MPI_COMM_WORLD, &big, &p);
  patch_standard_setup(&p, &big);
  for (lidx i = 0; i < p.n; i++) p.Dg[i] *= 0.1;
  ebe_precond bj = {0};
  ebe_precond_setup(&bj, PRECOND_BJACOBI, p.e, p.d->trace, p.n, p.Dg, p.fixed);
  if (coarse_create(p.d, 32, 6, &c)) FAIL("coarse_create: %s", ps_errmsg());
  coarse_setup(c, p.u, p.Dg, p.fixed);
  if (!c->ok) FAIL("A_c singular on the large patch");
  real *b = calloc((size_t)p.n + 1, sizeof(real));
  for (lidx l = 0; l < p.d->nown; l++) {
    const real *X = p.d->X + 3 * l;
    for (int q = 0; q < 3; q++)   /* smooth load: the error block Jacobi is slow on */
      b[3 * l + q] = p.fixed[3 * l + q] ? 0.0 : sin(M_PI * X[0] / big.side + q) * cos(0.5 * M_PI * X[1] / big.side);
  }
  two_ctx tc = {&bj, c};
  gmres_result r1, r2;
  patch_same_solution(&p, pc_bj, &tc, "bjacobi", pc_two, &tc, "twolevel", b, 1e-9, 20000, &r1, &r2);
  if (!(r2.iterations < r1.iterations)) FAIL("twolevel %d iterations, bjacobi %d", r2.iterations, r1.iterations);
  if (p.rank == 0)
    printf("t363: %d ranks, Galerkin %.1e, coarse dofs %d; GMRES iterations bjacobi %d, twolevel %d\n",
           p.nranks, gal, c->nc, r1.iterations, r2.iterations);
  free(b);
  ebe_precond_free(&bj);
  coarse_destroy(&c);
  patch_destroy(&p);
  MPI_Finalize();
  return 0;
}

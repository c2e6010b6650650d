/* NP: 1 2 3 */
/* t362_bjacobi: the element-by-element preconditioners of precond.c on a stretched, waved
 * membrane patch with cables, serial and split over the ranks.
 *  - bjacobi: for every owned node, M^-1 times the node's 3x3 diagonal block of K_eff,
 *    probed column by column with the operator itself (A e_j, the product GMRES uses),
 *    is the identity to 1e-10 — so the gathered blocks include the other ranks' elements,
 *    Dg, and the identity rows and columns of fixed dofs (one node has a single fixed
 *    component, so a block mixes fixed and free);
 *  - jacobi: M^-1 = 1 / diag(A), 1 at fixed dofs (the study's method, bit for bit);
 *  - both precondition GMRES to the same solution (1e-6 relative at rtol 1e-9), and block
 *    Jacobi needs no more iterations than point Jacobi on this patch;
 *  - with the element pass capturing the diagonals / blocks (ebe_set_capture, as runs do),
 *    both preconditioners are bit for bit those built from the stored K_e afterwards;
 *  - block3_inverse: a nonsymmetric block times its inverse is I to 1e-13; fixed
 *    components give identity rows and columns; a singular (rank-1, cable-like) block
 *    falls back to point Jacobi and reports it. */
#include "lib/amg_util.h"
#include "precond.h"

static void pc_apply(void *ctx, const real *x, real *y) { ebe_precond_apply(ctx, x, y); }

static void check_inverse_unit(void)
{
  const real A[9] = {4.0, 1.0, -0.5, 0.3, 3.0, 0.7, -0.2, 0.4, 2.5}, dg[3] = {1.0, 0.0, 0.5};
  const unsigned char none[3] = {0, 0, 0}, fix1[3] = {0, 1, 0};
  real inv[9];
  if (block3_inverse(A, dg, none, inv)) FAIL("regular block reported singular");
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) {
      real s = 0;
      for (int k = 0; k < 3; k++) s += (A[3 * r + k] + (r == k ? dg[r] : 0.0)) * inv[3 * k + c];
      if (fabs(s - (r == c)) > 1e-13) FAIL("B B^-1 [%d][%d] = %.17g", r, c, s);
    }
  if (block3_inverse(A, dg, fix1, inv)) FAIL("block with a fixed component reported singular");
  for (int k = 0; k < 3; k++)
    if (k != 1 && (inv[3 * 1 + k] != 0.0 || inv[3 * k + 1] != 0.0)) FAIL("fixed component coupled");
  if (inv[4] != 1.0) FAIL("fixed component: inverse diagonal %.17g, not 1", inv[4]);
  /* the free 2x2 part: [[5, -0.5], [-0.2, 3]]^-1 */
  real det = 5.0 * 3.0 - 0.5 * 0.2;
  if (fabs(inv[0] - 3.0 / det) > 1e-15 || fabs(inv[2] - 0.5 / det) > 1e-15 ||
      fabs(inv[6] - 0.2 / det) > 1e-15 || fabs(inv[8] - 5.0 / det) > 1e-15)
    FAIL("free part of a partly fixed block is not its 2x2 inverse");
  const real t[3] = {0.6, 0.0, 0.8};   /* EA/L t t^T: a cable node, no mass */
  real R[9], zero[3] = {0, 0, 0};
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) R[3 * r + c] = 1e5 * t[r] * t[c];
  if (!block3_inverse(R, zero, none, inv)) FAIL("rank-1 block not reported singular");
  if (inv[0] != 1.0 / R[0] || inv[4] != 1.0 || inv[8] != 1.0 / R[8] || inv[1] != 0.0)
    FAIL("singular block: not the point-Jacobi fallback");
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  check_inverse_unit();
  patch_spec s = {9, 7, 0.3, 2.0e8, 0.3, 3.0e-5, 3, 2.0e4, 2e-3, 5e-3};
  patch p;
  patch_create(MPI_COMM_WORLD, &s, &p);
  patch_standard_setup(&p, &s);

  ebe_precond bj = {0}, pj = {0};
  ebe_precond_setup(&bj, PRECOND_BJACOBI, p.e, p.d->trace, p.n, p.Dg, p.fixed);
  ebe_precond_setup(&pj, PRECOND_JACOBI, p.e, p.d->trace, p.n, p.Dg, p.fixed);
  if (bj.singular) FAIL("%lld singular blocks on a stretched patch", bj.singular);

  /* probe the operator: column j of every owned node's block, all ranks in step */
  real *x = calloc((size_t)p.n + 1, sizeof(real)), *y = calloc((size_t)p.n + 1, sizeof(real));
  real *blk = calloc((size_t)(3 * p.n) + 1, sizeof(real));   /* 9 per owned node */
  for (gidx g = 0; g < p.m.nnode; g++)
    for (int c = 0; c < 3; c++) {
      lidx l = decomp_local(p.d, g);
      int mine = l >= 0 && l < p.d->nown;
      if (mine) x[3 * l + c] = 1.0;
      patch_apply(&p, x, y);
      if (mine) {
        x[3 * l + c] = 0.0;
        for (int r = 0; r < 3; r++) blk[9 * l + 3 * r + c] = y[3 * l + r];
      }
    }
  real worst = 0;
  for (lidx l = 0; l < p.d->nown; l++)
    for (int r = 0; r < 3; r++) {
      for (int c = 0; c < 3; c++) {
        real sum = 0;
        for (int k = 0; k < 3; k++) sum += bj.inv[9 * l + 3 * r + k] * blk[9 * l + 3 * k + c];
        worst = fmax(worst, fabs(sum - (r == c)));
      }
      real d = blk[9 * l + 4 * r], want = p.fixed[3 * l + r] ? 1.0 : 1.0 / d;
      if (pj.inv[3 * l + r] != want) FAIL("jacobi inverse at node %d comp %d", (int)p.d->gnode[l], r);
    }
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, p.comm);
  if (!(worst <= 1e-10)) FAIL("|M^-1 B - I| = %.3e on %d ranks", worst, p.nranks);

  /* the element pass's capture gives the very same preconditioners */
  for (int what = EBE_CAPTURE_DIAG; what <= EBE_CAPTURE_BLOCKS; what++) {
    ebe_precond *ref = what == EBE_CAPTURE_DIAG ? &pj : &bj, cp = {0};
    ebe_set_capture(p.e, what);
    if (ebe_force_for_elems(p.e, p.u, p.v, 1.0, 0.0, 1, p.F) != KERN_OK) FAIL("element pass");
    if (p.e->captured != what) FAIL("capture %d not recorded", what);
    ebe_precond_setup(&cp, ref->kind, p.e, p.d->trace, p.n, p.Dg, p.fixed);
    size_t nv = (size_t)(what == EBE_CAPTURE_DIAG ? 1 : 3) * (size_t)p.n;
    if (memcmp(cp.inv, ref->inv, nv * sizeof(real))) FAIL("captured %s differs from the stored K_e's", what == EBE_CAPTURE_DIAG ? "diagonal" : "blocks");
    ebe_precond_free(&cp);
  }
  ebe_set_capture(p.e, 0);

  /* both precondition GMRES to the same solution */
  real *b = calloc((size_t)p.n + 1, sizeof(real));
  for (lidx l = 0; l < p.d->nown; l++)
    for (int c = 0; c < 3; c++)
      b[3 * l + c] = p.fixed[3 * l + c] ? 0.0 : cos(0.21 * (real)p.d->gnode[l] + c);
  gmres_result rj, rb;
  patch_same_solution(&p, pc_apply, &pj, "jacobi", pc_apply, &bj, "bjacobi", b, 1e-9, 5000, &rj, &rb);
  if (rb.iterations > rj.iterations) FAIL("bjacobi %d iterations > jacobi %d", rb.iterations, rj.iterations);
  if (p.rank == 0) printf("t362: %d ranks, GMRES iterations jacobi %d, bjacobi %d, |M^-1 B - I| %.1e\n",
                          p.nranks, rj.iterations, rb.iterations, worst);
  free(x); free(y); free(blk); free(b);
  ebe_precond_free(&bj); ebe_precond_free(&pj);
  patch_destroy(&p);
  MPI_Finalize();
  return 0;
}

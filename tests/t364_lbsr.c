/* NP: 1 2 3 */
/* t364_lbsr: the local block-sparse matrix of a rank's element matrices (lbsr.h) times a
 * vector equals ebe_apply's element-by-element product, row by row in element mode (ghost
 * rows are the same partial sums) and after the globalize, to 1e-13 relative, on a deck
 * with every element type: M3D4, M3D3, an M3D9, taut T3D2 cables and a MASS payload, at a
 * stretched, waved state; serial and split over the ranks by METIS.
 * Also: each rank's block count is the number of distinct (node, node) pairs its elements
 * couple (counted here by brute force); a second assembly after a new element pass holds
 * the new matrices (values refreshed, not accumulated); the product has the same bits on 1
 * and 2 threads; the element pass that sums into the blocks itself (ebe_set_scatter, one
 * thread) gives lbsr_assemble's bits, and is refused with more threads. */
#include "lib/amg_util.h"
#include "lbsr.h"

#include <omp.h>

/* 7 x 3 grid of nodes on z = 0 (id 1 + i + 7 j): M3D4 in columns 0-1 and 3, M3D3 in
 * column 2, one M3D9 over columns 4-5; cables from (1,0) and (5,0) down to a payload. */
static char *mixed_deck(size_t *len)
{
  size_t cap = 8192, k = 0;
  char *b = malloc(cap);
  k += snprintf(b + k, cap - k, "*HEADING\nlbsr test deck\n*NODE\n");
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 7; i++) k += snprintf(b + k, cap - k, "%d, %g, %g, 0\n", 1 + i + 7 * j, 0.1 * i, 0.1 * j);
  k += snprintf(b + k, cap - k, "22, 0.1, 0, -0.1\n23, 0.5, 0, -0.1\n24, 0.3, 0, -0.2\n");
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=M3D4, ELSET=Q\n");
  int e = 1;
  const int qcols[3] = {0, 1, 3};
  for (int c = 0; c < 3; c++)
    for (int j = 0; j < 2; j++) {
      int n0 = 1 + qcols[c] + 7 * j;
      k += snprintf(b + k, cap - k, "%d, %d, %d, %d, %d\n", e++, n0, n0 + 1, n0 + 8, n0 + 7);
    }
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=M3D3, ELSET=T\n");
  for (int j = 0; j < 2; j++) {
    int n0 = 3 + 7 * j;
    k += snprintf(b + k, cap - k, "%d, %d, %d, %d\n%d, %d, %d, %d\n", e, n0, n0 + 1, n0 + 8, e + 1, n0, n0 + 8,
                  n0 + 7);
    e += 2;
  }
  /* corners 5, 7, 21, 19; mid-sides 6, 14, 20, 12; centre 13 */
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=M3D9, ELSET=N\n%d, 5, 7, 21, 19, 6, 14, 20, 12, 13\n", e++);
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=T3D2, ELSET=L\n%d, 2, 22\n%d, 6, 23\n%d, 22, 24\n%d, 23, 24\n",
                e, e + 1, e + 2, e + 3);
  e += 4;
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=MASS, ELSET=P\n%d, 24\n", e);
  k += snprintf(b + k, cap - k,
                "*MATERIAL, NAME=FABRIC\n*ELASTIC\n2e8, 0.3\n*DENSITY\n10\n"
                "*MATERIAL, NAME=LINE\n*ELASTIC\n7e10, 0.3\n*DENSITY\n1000\n"
                "*MEMBRANE SECTION, ELSET=Q, MATERIAL=FABRIC\n3e-5\n"
                "*MEMBRANE SECTION, ELSET=T, MATERIAL=FABRIC\n3e-5\n"
                "*MEMBRANE SECTION, ELSET=N, MATERIAL=FABRIC\n3e-5\n"
                "*SOLID SECTION, ELSET=L, MATERIAL=LINE\n1e-6\n"
                "*MASS, ELSET=P\n2.5\n"
                "*STEP\n*DYNAMIC, ALPHA=-0.1\n1e-4, 1e-3\n*END STEP\n");
  *len = k;
  return b;
}

static void state(const decomp *d, real amp, real *u)
{
  for (lidx l = 0; l < d->nloc; l++) {
    const real *X = d->X + 3 * l;
    u[3 * l] = 2e-3 * X[0] + amp * sin(7.0 * X[1]);
    u[3 * l + 1] = 2e-3 * X[1] + amp * cos(5.0 * X[0]);
    u[3 * l + 2] = X[2] < 0 ? -0.02 : amp * sin(9.0 * X[0]) * sin(11.0 * X[1] + 0.3);
  }
}

/* distinct (node, node) pairs coupled by this rank's elements with matrices */
static lidx pair_count(const decomp *d)
{
  const lidx n = d->nloc;
  unsigned char *mark = calloc((size_t)n * n + 1, 1);
  lidx cnt = 0;
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    if (b->type == ELEM_MASS) continue;
    for (lidx i = 0; i < b->nelem; i++)
      for (int a = 0; a < b->nnode; a++)
        for (int c = 0; c < b->nnode; c++) {
          size_t q = (size_t)b->conn[i * b->nnode + a] * n + b->conn[i * b->nnode + c];
          cnt += !mark[q];
          mark[q] = 1;
        }
  }
  free(mark);
  return cnt;
}

static real max_abs(MPI_Comm c, const real *x, lidx n) { return patch_max_abs(c, x, n); }

/* |A x - EBE x| in element mode and after the globalize, against |EBE x| */
static void compare(const char *what, MPI_Comm comm, decomp *d, ebe_ctx *e, lbsr *A, int nranks)
{
  const lidx nl = 3 * d->nloc, n = 3 * d->nown;
  real *x = calloc((size_t)nl + 1, sizeof(real)), *ye = calloc((size_t)nl + 1, sizeof(real)),
       *ya = calloc((size_t)nl + 1, sizeof(real)), *df = calloc((size_t)nl + 1, sizeof(real));
  for (lidx l = 0; l < d->nown; l++)
    for (int c = 0; c < 3; c++) x[3 * l + c] = sin(0.37 * (real)d->gnode[l] + 1.3 * c) + 0.1 * c;
  comm_localize(d->trace, x, 3);
  ebe_apply(e, x, ye);
  lbsr_apply(A, x, ya);
  for (lidx i = 0; i < nl; i++) df[i] = ya[i] - ye[i];
  real err = max_abs(comm, df, nl), sc = max_abs(comm, ye, nl);
  if (!(sc > 0) || !(err <= 1e-13 * sc))
    FAIL("%s, %d ranks: element mode |A x - EBE x| = %.3e, |EBE x| = %.3e", what, nranks, err, sc);
  comm_globalize(d->trace, ye, 3);
  comm_globalize(d->trace, ya, 3);
  for (lidx i = 0; i < n; i++) df[i] = ya[i] - ye[i];
  err = max_abs(comm, df, n);
  sc = max_abs(comm, ye, n);
  if (!(err <= 1e-13 * sc)) FAIL("%s, %d ranks: globalized |A x - EBE x| = %.3e, |EBE x| = %.3e", what, nranks, err, sc);
  /* the same bits on 1 and 2 threads */
  int th = omp_get_max_threads();
  omp_set_num_threads(1);
  lbsr_apply(A, x, ye);
  omp_set_num_threads(2);
  lbsr_apply(A, x, ya);
  omp_set_num_threads(th);
  if (memcmp(ye, ya, (size_t)nl * sizeof(real))) FAIL("%s: the product differs between 1 and 2 threads", what);
  free(x); free(ye); free(ya); free(df);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank, nranks;
  MPI_Comm comm = MPI_COMM_WORLD;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &nranks);
  size_t len;
  char *deck = mixed_deck(&len);
  model m;
  if (deck_read_buffer("lbsr.inp", deck, len, &m)) FAIL("deck: %s", ps_errmsg());
  free(deck);
  int *part = calloc((size_t)m.nelem, sizeof *part), *owner = calloc((size_t)m.nnode, sizeof *owner);
  if (nranks > 1) {
    balance_weights w;
    balance_weights_default(&w);
    if (balance_partition(&m, "metis", nranks, &w, part)) FAIL("partition: %s", ps_errmsg());
  }
  balance_node_owners(&m, part, nranks, owner);
  decomp *d;
  if (decomp_create(comm, &m, part, owner, &d)) FAIL("decomp: %s", ps_errmsg());
  free(part); free(owner);
  ebe_ctx *e;
  if (ebe_create(d, &e)) FAIL("ebe: %s", ps_errmsg());
  const lidx nl = 3 * d->nloc;
  real *u = calloc((size_t)nl + 1, sizeof(real)), *v = calloc((size_t)nl + 1, sizeof(real)),
       *F = calloc((size_t)nl + 1, sizeof(real));
  lbsr *A;
  if (lbsr_create(d, &A)) FAIL("lbsr_create: %s", ps_errmsg());
  if (A->nrow != d->nloc) FAIL("%d rows for %d local nodes", (int)A->nrow, (int)d->nloc);
  lidx want = pair_count(d);
  if (A->nblk != want) FAIL("rank %d: %d blocks, its elements couple %d node pairs", rank, (int)A->nblk, (int)want);
  for (lidx r = 0; r < A->nrow; r++)
    for (lidx j = A->ptr[r] + 1; j < A->ptr[r + 1]; j++)
      if (A->col[j] <= A->col[j - 1]) FAIL("row %d: columns not ascending", (int)r);

  state(d, 1e-3, u);
  if (ebe_force_for_elems(e, u, v, 1.0, 0.0, 1, F) != KERN_OK) FAIL("element pass");
  lbsr_assemble(A, d);
  compare("first assembly", comm, d, e, A, nranks);
  /* another state and weight: the blocks must hold the new matrices only */
  state(d, 4e-3, u);
  if (ebe_force_for_elems(e, u, v, 0.9, 0.0, 1, F) != KERN_OK) FAIL("element pass");
  lbsr_assemble(A, d);
  compare("re-assembly", comm, d, e, A, nranks);
  {
    lbsr *B;
    if (lbsr_create(d, &B)) FAIL("lbsr_create: %s", ps_errmsg());
    const int th = omp_get_max_threads(), nt = e->nthreads;
    omp_set_num_threads(1);
    e->nthreads = 1;
    if (!ebe_set_scatter(e, B)) FAIL("the scatter path refused with one thread");
    if (ebe_force_for_elems(e, u, v, 0.9, 0.0, 1, F) != KERN_OK) FAIL("element pass");
    if (memcmp(A->val, B->val, (size_t)LBSR_BS * (size_t)A->nblk * sizeof(real)))
      FAIL("rank %d: the element pass's own sums differ from lbsr_assemble's", rank);
    ebe_set_scatter(e, NULL);
    e->nthreads = nt;
    omp_set_num_threads(th);
    if (nt > 1 && ebe_set_scatter(e, B)) FAIL("the scatter path accepted with %d threads", nt);
    ebe_set_scatter(e, NULL);
    lbsr_destroy(&B);
  }

  lbsr_destroy(&A);
  if (A) FAIL("lbsr_destroy did not null the handle");
  free(u); free(v); free(F);
  ebe_destroy(&e);
  decomp_destroy(&d);
  model_destroy(&m);
  MPI_Finalize();
  return 0;
}

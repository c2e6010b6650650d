/* amg.c: K_eff assembled into a parallel CSR and hypre BoomerAMG as its preconditioner.
 *
 * The matrix is the one the element-by-element product applies (operator.c op_apply):
 *   A_ij = sum_e K_e,ij (i, j free) + Dg_i delta_ij;  A_ij = delta_ij for a fixed row i;
 *   A_ij = 0 for a fixed column j != i  (x_j is zeroed before the product).
 * Numbering: owned nodes of rank r get contiguous global node numbers from
 * node0_r = sum of nown over lower ranks (MPI_Exscan); node g, component c is global dof
 * 3 g + c, so a rank's rows are contiguous as hypre's ParCSR wants. Ghosts learn their
 * owner's numbers through one localize of the numbers (exact as reals below 2^53).
 *
 * The pattern is built once, as 3x3 node blocks: owned rows hold the columns of every
 * element on any rank that touches the row's node; ghost rows (the rank's elements'
 * contributions to rows another rank owns) are sent to the owner, which merges their
 * columns and keeps, for every received block, its position. Every element entry has its
 * block position, so re-assembly is a straight scatter: a node loop gathers its corner
 * slots in ascending order (no atomics, same bits for any thread count), ghost rows go
 * to the owner in one neighbourhood exchange and are added in ascending neighbour order.
 *
 * BoomerAMG sees a copy made at set-up (amg_setup), so a lagged hierarchy stays the
 * preconditioner it was while amg_assemble keeps the values current for amg_matvec. */
#include "amg.h"
#include "eblock.h"
#include "env.h"
#include "error.h"
#include "timing.h"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_utilities.h>

#include <limits.h>
#include <math.h>

/* hypre's SuperLU_dist wrapper (built with HYPRE_USING_DSUPERLU; _hypre_parcsr_ls.h has these
 * with the internal type names, which are the same pointers) */
HYPRE_Int hypre_SLUDistSetup(HYPRE_Solver *solver, HYPRE_ParCSRMatrix A, HYPRE_Int print_level);
HYPRE_Int hypre_SLUDistSolve(void *solver, HYPRE_ParVector b, HYPRE_ParVector x);
HYPRE_Int hypre_SLUDistDestroy(void *solver);
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

struct amg {
  MPI_Comm comm, ncomm;     /* ncomm: distributed graph over the trace's neighbours */
  decomp *d;
  amg_opts o;
  lidx nown, nloc, n;       /* owned nodes, local nodes, system dofs 3 nown */
  HYPRE_BigInt node0, ilower, iupper;
  HYPRE_BigInt *gnid;       /* nloc: global node number (owner-contiguous) */
  /* owned rows as node blocks: row l has blocks rptr[l]..rptr[l+1], columns rcol ascending */
  lidx *rptr, *rdiag;
  HYPRE_BigInt *rcol;
  real *rval;               /* 9 per block, row-major 3x3 */
  /* ghost rows: local node l >= nown is row l - nown */
  lidx *hptr;
  HYPRE_BigInt *hcol;
  real *hval;
  lidx **pos;               /* per block: nelem*nnode*nnode block positions (rval or hval) */
  int *slot_blk;            /* per corner slot: its element block */
  /* ghost-row exchange, per trace neighbour */
  int nnbr;
  int *scnt, *sdsp, *rcnt, *rdsp;   /* in reals */
  real *sbuf, *rbuf;
  lidx nrecv;               /* received blocks */
  lidx *rpos;               /* received block k -> owned block position */
  real *fixl;               /* 3 nloc: 1 at fixed dofs (element mode) */
  /* point CSR of the owned rows, as hypre takes it */
  HYPRE_Int *ncols, *dsz, *osz;
  HYPRE_BigInt *rows, *cols;
  real *pval;
  long long rows_g, nnz_g;
  HYPRE_IJMatrix Aop, Apc;  /* current values (matvec) / frozen at set-up (preconditioner) */
  int op_current, assembled;
  HYPRE_Solver solver;
  int skind;                /* the kind `solver` was built as (opts.kind at set-up) */
  real *binv;               /* AMG_KIND_BJACOBI: 9 per owned node, inverse diagonal blocks */
  HYPRE_IJVector vb, vx;
  HYPRE_ParVector pb, px;
  real *zero;
  int setups, base_its, dump_rhs;
  int eager, probe, lagged;  /* reuse rule state (amg_should_rebuild) */
  double setup_s;
};

/* ---------- options ---------- */

/* An integer switch: *v = its value when it is set and not empty; returns whether it was. */
static int env_int(const char *s, int *v)
{
  if (!s || !*s) return 0;
  *v = atoi(s);
  return 1;
}

void amg_opts_default(amg_opts *o)
{
  *o = (amg_opts){AMG_COARSEN_NODAL, 4, 0.5, 8, 10, 6, 4, 2, 2.0, 5, 60,
                  AMG_KIND_BOOMER, 13, 14, 1, 2, 0, 1, 1, 0, 0, AMG_REBUILD_RULE};
  const ps_env *ev = env();
  const char *s;
  if ((s = ev->amg_coarsen)) {
    if (!strcasecmp(s, "unknown")) o->coarsen = AMG_COARSEN_UNKNOWN;
    else if (!strcasecmp(s, "nodal")) o->coarsen = AMG_COARSEN_NODAL;
  }
  if ((s = ev->amg_kind)) {
    if (!strcasecmp(s, "boomer") || !strcasecmp(s, "amg")) o->kind = AMG_KIND_BOOMER;
    else if (!strcasecmp(s, "lu")) o->kind = AMG_KIND_LU;
    else if (!strcasecmp(s, "ilu")) o->kind = AMG_KIND_ILU;
    else if (!strcasecmp(s, "bjacobi")) o->kind = AMG_KIND_BJACOBI;
  }
  if ((s = ev->amg_rebuild)) {
    if (!strcasecmp(s, "rule")) o->rebuild = AMG_REBUILD_RULE;
    else if (!strcasecmp(s, "never")) o->rebuild = AMG_REBUILD_NEVER;
    else if (!strcasecmp(s, "always")) o->rebuild = AMG_REBUILD_ALWAYS;
  }
  env_int(ev->amg_nodal, &o->nodal_norm);
  if ((s = ev->amg_strong)) o->strong = atof(s);
  if ((s = ev->amg_grow)) o->grow = atof(s);
  env_int(ev->amg_slack, &o->slack);
  if (env_int(ev->amg_relax, &o->relax)) o->relax_down = o->relax_up = -1;
  env_int(ev->amg_relax_down, &o->relax_down);
  env_int(ev->amg_relax_up, &o->relax_up);
  env_int(ev->amg_sweeps, &o->sweeps);
  env_int(ev->amg_cheby, &o->cheby_order);
  env_int(ev->amg_smooth, &o->smooth_type);
  env_int(ev->amg_smooth_levels, &o->smooth_levels);
  env_int(ev->amg_cycle, &o->cycle_type);
  env_int(ev->amg_ctype, &o->coarsen_type);
  env_int(ev->amg_interp, &o->interp_type);
  env_int(ev->amg_ilu_type, &o->ilu_type);
  env_int(ev->amg_ilu_level, &o->ilu_level);
  env_int(ev->amg_agg, &o->agg_levels);
  env_int(ev->amg_pmax, &o->pmax);
  env_int(ev->amg_cap, &o->cap);
}

void amg_set_opts(amg *a, const amg_opts *o)
{
  a->o = *o;
  a->eager = a->probe = a->lagged = 0;  /* new options: the reuse rule starts over */
}

/* eager reuse: keep a fresh hierarchy for one solve every AMG_PROBE set-ups
 * (PARASOL_AMG_PROBE overrides) */
#define AMG_PROBE 25

/* ---------- library ---------- */

static int lib_state;  /* 0 never, 1 initialized, 2 finalized */

int amg_library_init(void)
{
  if (lib_state == 0) {
    HYPRE_Init();
    lib_state = 1;
  }
  return PS_OK;
}

void amg_library_finalize(void)
{
  if (lib_state == 1) {
    HYPRE_Finalize();
    lib_state = 2;
  }
}

/* ---------- pattern helpers ---------- */

static int cmp_big(const void *x, const void *y)
{
  HYPRE_BigInt a = *(const HYPRE_BigInt *)x, b = *(const HYPRE_BigInt *)y;
  return (a > b) - (a < b);
}

static lidx sort_unique(HYPRE_BigInt *v, lidx n)
{
  if (n == 0) return 0;
  qsort(v, (size_t)n, sizeof *v, cmp_big);
  lidx m = 1;
  for (lidx k = 1; k < n; k++)
    if (v[k] != v[m - 1]) v[m++] = v[k];
  return m;
}

static lidx find_col(const HYPRE_BigInt *col, lidx lo, lidx hi, HYPRE_BigInt g)
{
  while (lo < hi) {
    lidx mid = lo + (hi - lo) / 2;
    if (col[mid] < g) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/* Columns (global node numbers) of local node l from this rank's elements, appended to
 * buf; returns the count (with repeats). */
static lidx local_cols(const amg *a, lidx l, HYPRE_BigInt *buf)
{
  const decomp *d = a->d;
  lidx m = 0;
  for (lidx k = d->slot_ptr[l]; k < d->slot_ptr[l + 1]; k++) {
    lidx s = d->slot[k];
    const elem_block *b = &d->blocks[a->slot_blk[s]];
    if (b->type == ELEM_MASS) continue;
    lidx i = (s - b->slot0) / b->nnode;
    const lidx *cn = b->conn + (size_t)i * b->nnode;
    for (int j = 0; j < b->nnode; j++) buf[m++] = a->gnid[cn[j]];
  }
  return m;
}

static lidx max_local_cols(const decomp *d)
{
  lidx mx = 0;
  int maxn = 1;
  for (int bi = 0; bi < d->nblock; bi++)
    if (d->blocks[bi].nnode > maxn) maxn = d->blocks[bi].nnode;
  for (lidx l = 0; l < d->nloc; l++) {
    lidx c = (d->slot_ptr[l + 1] - d->slot_ptr[l]) * maxn;
    if (c > mx) mx = c;
  }
  return mx;
}

/* ---------- hypre objects ---------- */

static void ij_create(amg *a, HYPRE_IJMatrix *A)
{
  HYPRE_IJMatrixCreate(a->comm, a->ilower, a->iupper, a->ilower, a->iupper, A);
  HYPRE_IJMatrixSetObjectType(*A, HYPRE_PARCSR);
  HYPRE_IJMatrixSetDiagOffdSizes(*A, a->dsz, a->osz);
  HYPRE_IJMatrixInitialize(*A);
  if (a->n > 0) HYPRE_IJMatrixSetValues(*A, a->n, a->ncols, a->rows, a->cols, a->pval);
  HYPRE_IJMatrixAssemble(*A);
}

static void vec_create(amg *a, HYPRE_IJVector *v, HYPRE_ParVector *pv)
{
  HYPRE_IJVectorCreate(a->comm, a->ilower, a->iupper, v);
  HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(*v);
  if (a->n > 0) HYPRE_IJVectorSetValues(*v, a->n, a->rows, a->zero);
  HYPRE_IJVectorAssemble(*v);
  HYPRE_IJVectorGetObject(*v, (void **)pv);
}

static void vec_set(amg *a, HYPRE_IJVector v, const real *x)
{
  if (a->n > 0) HYPRE_IJVectorSetValues(v, a->n, a->rows, x);
}

static void vec_get(amg *a, HYPRE_IJVector v, real *x)
{
  if (a->n > 0) HYPRE_IJVectorGetValues(v, a->n, a->rows, x);
}

static void solver_destroy(amg *a)
{
  if (!a->solver) return;
  switch (a->skind) {
  case AMG_KIND_LU: hypre_SLUDistDestroy(a->solver); break;
  case AMG_KIND_ILU: HYPRE_ILUDestroy(a->solver); break;
  default: HYPRE_BoomerAMGDestroy(a->solver); break;
  }
  a->solver = NULL;
}

/* inverse of a 3x3 block (row-major); a singular block gets the identity */
static void inv3(const real *A, real *X)
{
  real c00 = A[4] * A[8] - A[5] * A[7], c01 = A[5] * A[6] - A[3] * A[8], c02 = A[3] * A[7] - A[4] * A[6];
  real det = A[0] * c00 + A[1] * c01 + A[2] * c02;
  if (!(det != 0.0) || !isfinite(det)) {
    for (int k = 0; k < 9; k++) X[k] = (k % 4 == 0);
    return;
  }
  real id = 1.0 / det;
  X[0] = c00 * id; X[1] = (A[2] * A[7] - A[1] * A[8]) * id; X[2] = (A[1] * A[5] - A[2] * A[4]) * id;
  X[3] = c01 * id; X[4] = (A[0] * A[8] - A[2] * A[6]) * id; X[5] = (A[2] * A[3] - A[0] * A[5]) * id;
  X[6] = c02 * id; X[7] = (A[1] * A[6] - A[0] * A[7]) * id; X[8] = (A[0] * A[4] - A[1] * A[3]) * id;
}

/* ---------- create / destroy ---------- */

int amg_create(MPI_Comm comm, decomp *d, amg **out)
{
  amg *a = ps_calloc(1, sizeof *a);
  comm_trace *t = d->trace;
  a->comm = comm;
  a->d = d;
  amg_opts_default(&a->o);
  a->nown = d->nown;
  a->nloc = d->nloc;
  a->n = 3 * d->nown;
  a->base_its = -1;

  /* global numbering */
  long long own = d->nown, first = 0, total = 0;
  MPI_Exscan(&own, &first, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (d->rank == 0) first = 0;
  MPI_Allreduce(&own, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (3 * total > (long long)INT_MAX && sizeof(HYPRE_BigInt) < 8) {
    free(a);
    return ps_error(PS_EINPUT, "amg: %lld equations exceed hypre's 32-bit indices (this hypre "
                    "build has no HYPRE_BIGINT); use --precond jacobi", 3 * total);
  }
  a->rows_g = 3 * total;
  a->node0 = (HYPRE_BigInt)first;
  a->ilower = 3 * a->node0;
  a->iupper = a->ilower + a->n - 1;
  real *g = ps_malloc((size_t)(3 * d->nloc + 1) * sizeof *g);
  for (lidx l = 0; l < d->nown; l++) g[l] = (real)(first + l);
  comm_localize(t, g, 1);
  a->gnid = ps_malloc((size_t)(d->nloc + 1) * sizeof *a->gnid);
  for (lidx l = 0; l < d->nloc; l++) a->gnid[l] = (HYPRE_BigInt)g[l];
  free(g);

  a->slot_blk = ps_malloc((size_t)(d->nslot + 1) * sizeof *a->slot_blk);
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    for (lidx k = 0; k < b->nelem * b->nnode; k++) a->slot_blk[b->slot0 + k] = bi;
  }

  /* ghost rows: local columns only */
  lidx nghost = d->nloc - d->nown, mx = max_local_cols(d);
  HYPRE_BigInt *buf = ps_malloc((size_t)(mx + 1) * sizeof *buf);
  a->hptr = ps_calloc((size_t)nghost + 1, sizeof *a->hptr);
  size_t hcap = 16;
  a->hcol = ps_malloc(hcap * sizeof *a->hcol);
  for (lidx h = 0; h < nghost; h++) {
    lidx m = sort_unique(buf, local_cols(a, d->nown + h, buf));
    if ((size_t)(a->hptr[h] + m) > hcap) {
      while ((size_t)(a->hptr[h] + m) > hcap) hcap *= 2;
      a->hcol = ps_realloc(a->hcol, hcap * sizeof *a->hcol);
    }
    memcpy(a->hcol + a->hptr[h], buf, (size_t)m * sizeof *buf);
    a->hptr[h + 1] = a->hptr[h] + m;
  }

  /* send the ghost rows' columns to their owners: per ghost [count, columns...] */
  a->nnbr = t->nnbr;
  int nn = t->nnbr;
  const int *nbr = nn ? t->nbr : &d->rank;
  /* unit weights, not MPI_UNWEIGHTED: that sentinel trips gcc's -Wstringop-overread */
  int *wgt = ps_malloc((size_t)(nn + 1) * sizeof *wgt);
  for (int s = 0; s <= nn; s++) wgt[s] = 1;
  MPI_Dist_graph_create_adjacent(comm, nn, nbr, wgt, nn, nbr, wgt, MPI_INFO_NULL, 0, &a->ncomm);
  free(wgt);
  int *pscnt = ps_calloc((size_t)nn + 1, sizeof(int)), *psdsp = ps_calloc((size_t)nn + 1, sizeof(int));
  int *prcnt = ps_calloc((size_t)nn + 1, sizeof(int)), *prdsp = ps_calloc((size_t)nn + 1, sizeof(int));
  a->scnt = ps_calloc((size_t)nn + 1, sizeof(int)); a->sdsp = ps_calloc((size_t)nn + 1, sizeof(int));
  a->rcnt = ps_calloc((size_t)nn + 1, sizeof(int)); a->rdsp = ps_calloc((size_t)nn + 1, sizeof(int));
  long long ptot = 0, stot = 0;
  for (int s = 0; s < nn; s++) {
    long long c = 0, blocks = 0;
    for (lidx k = t->recv_ptr[s]; k < t->recv_ptr[s + 1]; k++) {
      lidx h = t->recv_idx[k] - d->nown;
      c += 1 + (a->hptr[h + 1] - a->hptr[h]);
      blocks += a->hptr[h + 1] - a->hptr[h];
    }
    psdsp[s] = (int)ptot; pscnt[s] = (int)c; ptot += c;
    a->sdsp[s] = (int)(9 * stot); a->scnt[s] = (int)(9 * blocks); stot += blocks;
  }
  long long *psend = ps_malloc((size_t)(ptot + 1) * sizeof *psend);
  for (int s = 0; s < nn; s++) {
    long long *p = psend + psdsp[s];
    for (lidx k = t->recv_ptr[s]; k < t->recv_ptr[s + 1]; k++) {
      lidx h = t->recv_idx[k] - d->nown;
      *p++ = a->hptr[h + 1] - a->hptr[h];
      for (lidx j = a->hptr[h]; j < a->hptr[h + 1]; j++) *p++ = a->hcol[j];
    }
  }
  MPI_Neighbor_alltoall(pscnt, 1, MPI_INT, prcnt, 1, MPI_INT, a->ncomm);
  long long prtot = 0;
  for (int s = 0; s < nn; s++) { prdsp[s] = (int)prtot; prtot += prcnt[s]; }
  long long *precv = ps_malloc((size_t)(prtot + 1) * sizeof *precv);
  MPI_Neighbor_alltoallv(psend, pscnt, psdsp, MPI_LONG_LONG, precv, prcnt, prdsp, MPI_LONG_LONG,
                         a->ncomm);

  /* owned rows: local columns plus the received ones */
  lidx *extra = ps_calloc((size_t)d->nown + 1, sizeof *extra);
  {
    long long q = 0;
    for (int s = 0; s < nn; s++)
      for (lidx k = t->send_ptr[s]; k < t->send_ptr[s + 1]; k++) {
        lidx c = (lidx)precv[q];
        extra[t->send_idx[k]] += c;
        q += 1 + c;
      }
  }
  HYPRE_BigInt **xcol = ps_calloc((size_t)d->nown + 1, sizeof *xcol);
  lidx *xfill = ps_calloc((size_t)d->nown + 1, sizeof *xfill);
  {
    long long q = 0;
    for (int s = 0; s < nn; s++)
      for (lidx k = t->send_ptr[s]; k < t->send_ptr[s + 1]; k++) {
        lidx l = t->send_idx[k], c = (lidx)precv[q++];
        if (!xcol[l]) xcol[l] = ps_malloc((size_t)extra[l] * sizeof **xcol);
        for (lidx j = 0; j < c; j++) xcol[l][xfill[l]++] = (HYPRE_BigInt)precv[q++];
      }
  }
  a->rptr = ps_calloc((size_t)d->nown + 1, sizeof *a->rptr);
  a->rdiag = ps_malloc((size_t)(d->nown + 1) * sizeof *a->rdiag);
  size_t rcap = 16;
  a->rcol = ps_malloc(rcap * sizeof *a->rcol);
  for (lidx l = 0; l < d->nown; l++) {
    HYPRE_BigInt *w = ps_malloc((size_t)(mx + extra[l] + 2) * sizeof *w);
    lidx m = local_cols(a, l, w);
    if (extra[l]) memcpy(w + m, xcol[l], (size_t)extra[l] * sizeof *w);
    m += extra[l];
    w[m++] = a->gnid[l];  /* the diagonal block always exists (Dg, identity rows) */
    m = sort_unique(w, m);
    if ((size_t)(a->rptr[l] + m) > rcap) {
      while ((size_t)(a->rptr[l] + m) > rcap) rcap *= 2;
      a->rcol = ps_realloc(a->rcol, rcap * sizeof *a->rcol);
    }
    memcpy(a->rcol + a->rptr[l], w, (size_t)m * sizeof *w);
    a->rptr[l + 1] = a->rptr[l] + m;
    a->rdiag[l] = find_col(a->rcol, a->rptr[l], a->rptr[l + 1], a->gnid[l]);
    free(w);
    free(xcol[l]);
  }
  free(xcol); free(xfill); free(extra);

  /* received block -> owned block position */
  long long nrecv = 0;
  for (int s = 0; s < nn; s++) {
    long long blocks = 0, q = prdsp[s];
    for (lidx k = t->send_ptr[s]; k < t->send_ptr[s + 1]; k++) {
      lidx c = (lidx)precv[q];
      blocks += c;
      q += 1 + c;
    }
    a->rdsp[s] = (int)(9 * nrecv); a->rcnt[s] = (int)(9 * blocks); nrecv += blocks;
  }
  a->nrecv = (lidx)nrecv;
  a->rpos = ps_malloc((size_t)(nrecv + 1) * sizeof *a->rpos);
  {
    long long q = 0, r = 0;
    for (int s = 0; s < nn; s++)
      for (lidx k = t->send_ptr[s]; k < t->send_ptr[s + 1]; k++) {
        lidx l = t->send_idx[k], c = (lidx)precv[q++];
        for (lidx j = 0; j < c; j++)
          a->rpos[r++] = find_col(a->rcol, a->rptr[l], a->rptr[l + 1], (HYPRE_BigInt)precv[q++]);
      }
  }
  free(psend); free(precv); free(pscnt); free(psdsp); free(prcnt); free(prdsp);
  free(buf);

  /* element entry -> block position */
  a->pos = ps_calloc((size_t)d->nblock + 1, sizeof *a->pos);
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    if (b->type == ELEM_MASS) continue;
    int nn2 = b->nnode;
    a->pos[bi] = ps_malloc((size_t)b->nelem * nn2 * nn2 * sizeof **a->pos + 1);
    for (lidx i = 0; i < b->nelem; i++) {
      const lidx *cn = b->conn + (size_t)i * nn2;
      for (int r = 0; r < nn2; r++) {
        lidx l = cn[r];
        for (int c = 0; c < nn2; c++) {
          HYPRE_BigInt gc = a->gnid[cn[c]];
          lidx p = l < d->nown ? find_col(a->rcol, a->rptr[l], a->rptr[l + 1], gc)
                               : find_col(a->hcol, a->hptr[l - d->nown], a->hptr[l - d->nown + 1], gc);
          a->pos[bi][((size_t)i * nn2 + r) * nn2 + c] = p;
        }
      }
    }
  }

  lidx nb = a->rptr[d->nown], nh = a->hptr[nghost];
  a->rval = ps_calloc((size_t)(9 * nb + 1), sizeof(real));
  a->hval = ps_calloc((size_t)(9 * nh + 1), sizeof(real));
  a->sbuf = ps_malloc((size_t)(9 * stot + 1) * sizeof(real));
  a->rbuf = ps_malloc((size_t)(9 * nrecv + 1) * sizeof(real));
  a->fixl = ps_malloc((size_t)(3 * d->nloc + 1) * sizeof(real));

  /* point CSR index arrays and hypre's preallocation sizes */
  lidx n = a->n;
  a->ncols = ps_malloc((size_t)(n + 1) * sizeof *a->ncols);
  a->dsz = ps_malloc((size_t)(n + 1) * sizeof *a->dsz);
  a->osz = ps_malloc((size_t)(n + 1) * sizeof *a->osz);
  a->rows = ps_malloc((size_t)(n + 1) * sizeof *a->rows);
  a->cols = ps_malloc((size_t)(9 * nb + 1) * sizeof *a->cols);
  a->pval = ps_calloc((size_t)(9 * nb + 1), sizeof(real));
  a->zero = ps_calloc((size_t)(n + 1), sizeof(real));
  size_t k = 0;
  for (lidx l = 0; l < d->nown; l++) {
    lidx len = a->rptr[l + 1] - a->rptr[l], nd = 0;
    for (lidx j = a->rptr[l]; j < a->rptr[l + 1]; j++)
      nd += a->rcol[j] >= a->node0 && a->rcol[j] < a->node0 + d->nown;
    for (int c = 0; c < 3; c++) {
      lidx r = 3 * l + c;
      a->rows[r] = a->ilower + r;
      a->ncols[r] = 3 * len;
      a->dsz[r] = 3 * nd;
      a->osz[r] = 3 * (len - nd);
      for (lidx j = a->rptr[l]; j < a->rptr[l + 1]; j++)
        for (int cb = 0; cb < 3; cb++) a->cols[k++] = 3 * a->rcol[j] + cb;
    }
  }
  long long nnz = 9LL * nb;
  MPI_Allreduce(&nnz, &a->nnz_g, 1, MPI_LONG_LONG, MPI_SUM, comm);

  vec_create(a, &a->vb, &a->pb);
  vec_create(a, &a->vx, &a->px);
  *out = a;
  return PS_OK;
}

void amg_destroy(amg **ap)
{
  amg *a = *ap;
  if (!a) return;
  solver_destroy(a);
  if (a->Apc) HYPRE_IJMatrixDestroy(a->Apc);
  if (a->Aop) HYPRE_IJMatrixDestroy(a->Aop);
  HYPRE_IJVectorDestroy(a->vb);
  HYPRE_IJVectorDestroy(a->vx);
  MPI_Comm_free(&a->ncomm);
  if (a->pos)
    for (int bi = 0; bi < a->d->nblock; bi++) free(a->pos[bi]);
  free(a->pos); free(a->gnid); free(a->rptr); free(a->rdiag); free(a->rcol); free(a->rval);
  free(a->hptr); free(a->hcol); free(a->hval); free(a->slot_blk);
  free(a->scnt); free(a->sdsp); free(a->rcnt); free(a->rdsp); free(a->sbuf); free(a->rbuf);
  free(a->rpos); free(a->fixl); free(a->ncols); free(a->dsz); free(a->osz); free(a->rows);
  free(a->cols); free(a->pval); free(a->zero); free(a->binv);
  free(a);
  *ap = NULL;
}

/* ---------- assembly ---------- */

int amg_assemble(amg *a, const real *Dg, const unsigned char *fixed)
{
  decomp *d = a->d;
  comm_trace *t = d->trace;
  timing_start(PH_MAT_ASSEMBLE);
  for (lidx i = 0; i < a->n; i++) a->fixl[i] = fixed && fixed[i] ? 1.0 : 0.0;
  comm_localize(t, a->fixl, 3);
  memset(a->rval, 0, (size_t)9 * a->rptr[a->nown] * sizeof(real));
  memset(a->hval, 0, (size_t)9 * a->hptr[a->nloc - a->nown] * sizeof(real));

  /* node rows gather their corner slots in ascending order: race-free, fixed order */
#pragma omp parallel for schedule(static) if (d->nloc >= 256)
  for (lidx l = 0; l < d->nloc; l++) {
    real *V = l < a->nown ? a->rval : a->hval;
    for (lidx k = d->slot_ptr[l]; k < d->slot_ptr[l + 1]; k++) {
      lidx s = d->slot[k];
      int bi = a->slot_blk[s];
      const elem_block *b = &d->blocks[bi];
      if (!b->K) continue;
      const int nn = b->nnode, nd = b->ndof;
      lidx i = (s - b->slot0) / nn;
      int r = (int)((s - b->slot0) % nn);
      const lidx *cn = b->conn + (size_t)i * nn;
      const lidx *p = a->pos[bi] + ((size_t)i * nn + r) * nn;
      const real *Ke = b->K + (size_t)i * nd * nd;
      for (int c = 0; c < nn; c++) {
        real *B = V + 9 * (size_t)p[c];
        const real *fx = a->fixl + 3 * (size_t)cn[c];
        for (int ra = 0; ra < 3; ra++)
          for (int cb = 0; cb < 3; cb++)
            if (fx[cb] == 0.0) B[3 * ra + cb] += Ke[eblock_kidx(nd, 3 * r + ra, 3 * c + cb)];
      }
    }
  }

  /* ghost rows to their owners; added in ascending neighbour order */
  for (int s = 0; s < a->nnbr; s++) {
    real *q = a->sbuf + a->sdsp[s];
    for (lidx k = t->recv_ptr[s]; k < t->recv_ptr[s + 1]; k++) {
      lidx h = t->recv_idx[k] - a->nown;
      size_t len = (size_t)9 * (a->hptr[h + 1] - a->hptr[h]);
      memcpy(q, a->hval + 9 * (size_t)a->hptr[h], len * sizeof(real));
      q += len;
    }
  }
  timing_wait_begin();
  MPI_Neighbor_alltoallv(a->sbuf, a->scnt, a->sdsp, MPI_DOUBLE, a->rbuf, a->rcnt, a->rdsp,
                         MPI_DOUBLE, a->ncomm);
  timing_wait_end();
  for (lidx k = 0; k < a->nrecv; k++) {
    real *B = a->rval + 9 * (size_t)a->rpos[k];
    const real *R = a->rbuf + 9 * (size_t)k;
    for (int j = 0; j < 9; j++) B[j] += R[j];
  }

  /* rows: Dirichlet -> identity, otherwise + Dg on the diagonal; then point CSR */
#pragma omp parallel for schedule(static) if (a->nown >= 256)
  for (lidx l = 0; l < a->nown; l++) {
    lidx p0 = a->rptr[l], len = a->rptr[l + 1] - p0;
    for (int c = 0; c < 3; c++) {
      lidx r = 3 * l + c;
      real *D = a->rval + 9 * (size_t)a->rdiag[l];
      if (fixed && fixed[r]) {
        for (lidx j = p0; j < p0 + len; j++)
          for (int cb = 0; cb < 3; cb++) a->rval[9 * (size_t)j + 3 * c + cb] = 0.0;
        D[4 * c] = 1.0;
      } else if (Dg) {
        D[4 * c] += Dg[r];
      }
      real *pv = a->pval + 9 * (size_t)p0 + (size_t)c * 3 * len;
      for (lidx j = 0; j < len; j++)
        for (int cb = 0; cb < 3; cb++) pv[3 * j + cb] = a->rval[9 * (size_t)(p0 + j) + 3 * c + cb];
    }
  }
  a->op_current = 0;
  a->assembled = 1;
  timing_stop(PH_MAT_ASSEMBLE);
  return PS_OK;
}

/* ---------- preconditioner ---------- */

int amg_setup(amg *a)
{
  CHECK(a->assembled, PS_EINTERNAL, "amg_setup before amg_assemble");
  timing_start(PH_GMRES_AMG_SETUP);
  double t0 = MPI_Wtime();
  solver_destroy(a);
  if (a->Apc) HYPRE_IJMatrixDestroy(a->Apc);
  a->Apc = NULL;
  const amg_opts *o = &a->o;
  a->skind = o->kind;
  int err = 0;
  if (o->kind == AMG_KIND_BJACOBI) {
    if (!a->binv) a->binv = ps_malloc((size_t)(9 * a->nown + 1) * sizeof(real));
    for (lidx l = 0; l < a->nown; l++) inv3(a->rval + 9 * (size_t)a->rdiag[l], a->binv + 9 * (size_t)l);
  } else {
    ij_create(a, &a->Apc);
    HYPRE_ParCSRMatrix A;
    HYPRE_IJMatrixGetObject(a->Apc, (void **)&A);
    const char *pl = env()->amg_print;
    HYPRE_ClearAllErrors();
    if (o->kind == AMG_KIND_LU) {
      err = hypre_SLUDistSetup(&a->solver, A, pl ? atoi(pl) : 0);
    } else if (o->kind == AMG_KIND_ILU) {
      HYPRE_ILUCreate(&a->solver);
      HYPRE_ILUSetType(a->solver, o->ilu_type);
      HYPRE_ILUSetLevelOfFill(a->solver, o->ilu_level);
      HYPRE_ILUSetMaxIter(a->solver, 1);
      HYPRE_ILUSetTol(a->solver, 0.0);
      HYPRE_ILUSetPrintLevel(a->solver, pl ? atoi(pl) : 0);
      err = HYPRE_ILUSetup(a->solver, A, a->pb, a->px);
    } else {
      HYPRE_BoomerAMGCreate(&a->solver);
      HYPRE_Solver s = a->solver;
      HYPRE_BoomerAMGSetPrintLevel(s, pl ? atoi(pl) : 0);
      HYPRE_BoomerAMGSetMaxIter(s, 1);
      HYPRE_BoomerAMGSetTol(s, 0.0);
      HYPRE_BoomerAMGSetNumFunctions(s, 3);
      HYPRE_BoomerAMGSetNodal(s, o->coarsen == AMG_COARSEN_NODAL ? o->nodal_norm : 0);
      HYPRE_BoomerAMGSetStrongThreshold(s, o->strong);
      HYPRE_BoomerAMGSetCoarsenType(s, o->coarsen_type);
      HYPRE_BoomerAMGSetInterpType(s, o->interp_type);
      HYPRE_BoomerAMGSetPMaxElmts(s, o->pmax);
      HYPRE_BoomerAMGSetAggNumLevels(s, o->agg_levels);
      HYPRE_BoomerAMGSetCycleType(s, o->cycle_type);
      HYPRE_BoomerAMGSetRelaxType(s, o->relax);
      HYPRE_BoomerAMGSetNumSweeps(s, o->sweeps);
      if (o->relax_down >= 0) HYPRE_BoomerAMGSetCycleRelaxType(s, o->relax_down, 1);
      if (o->relax_up >= 0) HYPRE_BoomerAMGSetCycleRelaxType(s, o->relax_up, 2);
      HYPRE_BoomerAMGSetCycleRelaxType(s, 9, 3);  /* coarsest: Gaussian elimination */
      HYPRE_BoomerAMGSetCycleNumSweeps(s, 1, 3);
      HYPRE_BoomerAMGSetChebyOrder(s, o->cheby_order);
      if (o->smooth_type > 0) {
        HYPRE_BoomerAMGSetSmoothType(s, o->smooth_type);
        HYPRE_BoomerAMGSetSmoothNumLevels(s, o->smooth_levels);
        HYPRE_BoomerAMGSetSmoothNumSweeps(s, o->sweeps);
        if (o->smooth_type == 5) { HYPRE_BoomerAMGSetILUType(s, o->ilu_type); HYPRE_BoomerAMGSetILULevel(s, o->ilu_level); }
        if (o->smooth_type == 6) { HYPRE_BoomerAMGSetDomainType(s, 2); HYPRE_BoomerAMGSetOverlap(s, 0);
                                   HYPRE_BoomerAMGSetVariant(s, 0); HYPRE_BoomerAMGSetSchwarzRlxWeight(s, 1.0); }
      }
      err = HYPRE_BoomerAMGSetup(s, A, a->pb, a->px);
    }
  }
  a->setup_s += MPI_Wtime() - t0;
  a->setups++;
  a->base_its = -1;
  a->lagged = 0;
  timing_count(CNT_AMG_SETUPS, 1);
  timing_stop(PH_GMRES_AMG_SETUP);
  int bad = err != 0 && !HYPRE_CheckError(err, HYPRE_ERROR_CONV), any;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, a->comm);
  HYPRE_ClearAllErrors();
  CHECK(!any, PS_ENUMERIC, "amg: preconditioner set-up failed (hypre error %d)", err);
  if (env()->amg_dump && a->setups == atoi(env()->amg_dump) && a->Apc) {
    HYPRE_IJMatrixPrint(a->Apc, "amg_dump.A");
    a->dump_rhs = 1;
  }
  return PS_OK;
}

void amg_apply(void *ctx, const real *x, real *y)
{
  amg *a = ctx;
  if (a->setups == 0) {  /* no set-up yet: identity, rather than a crash */
    memcpy(y, x, (size_t)a->n * sizeof(real));
    return;
  }
  if (a->skind == AMG_KIND_BJACOBI) {
    for (lidx l = 0; l < a->nown; l++) {
      const real *B = a->binv + 9 * (size_t)l, *v = x + 3 * (size_t)l;
      real *w = y + 3 * (size_t)l;
      w[0] = B[0] * v[0] + B[1] * v[1] + B[2] * v[2];
      w[1] = B[3] * v[0] + B[4] * v[1] + B[5] * v[2];
      w[2] = B[6] * v[0] + B[7] * v[1] + B[8] * v[2];
    }
    return;
  }
  vec_set(a, a->vb, x);
  if (a->dump_rhs) { HYPRE_IJVectorPrint(a->vb, "amg_dump.b"); a->dump_rhs = 0; }
  vec_set(a, a->vx, a->zero);
  HYPRE_ParCSRMatrix A;
  HYPRE_IJMatrixGetObject(a->Apc, (void **)&A);
  if (a->skind == AMG_KIND_LU) hypre_SLUDistSolve(a->solver, a->pb, a->px);
  else if (a->skind == AMG_KIND_ILU) HYPRE_ILUSolve(a->solver, A, a->pb, a->px);
  else HYPRE_BoomerAMGSolve(a->solver, A, a->pb, a->px);
  vec_get(a, a->vx, y);
}

int amg_should_rebuild(amg *a, int its)
{
  if (a->setups == 0) return 1;
  if (a->o.rebuild == AMG_REBUILD_ALWAYS) return 1;
  if (a->o.rebuild == AMG_REBUILD_NEVER) return 0;
  if (its < 0) return 0;
  /* a fresh hierarchy is as good as this one gets: its count is the baseline. In eager
   * mode (the last lagged hierarchy went stale after one solve) rebuild right away, but
   * every AMG_PROBE-th time keep it for one solve to see whether lagging pays again. */
  if (a->base_its < 0) {
    a->base_its = its;
    if (!a->eager) return 0;
    const char *pe = env()->amg_probe;
    if (++a->probe >= (pe ? atoi(pe) : AMG_PROBE)) { a->probe = 0; return 0; }
    return 1;
  }
  real lim = a->o.grow * a->base_its;
  if (lim < a->base_its + a->o.slack) lim = a->base_its + a->o.slack;
  int stale = its > lim || (its > a->o.cap && a->base_its <= a->o.cap);
  /* stale after exactly one lagged solve: the matrix moves faster than lagging pays */
  a->eager = stale && a->lagged == 0;
  a->lagged = stale ? 0 : a->lagged + 1;
  return stale;
}

int amg_matvec(amg *a, const real *x, real *y)
{
  CHECK(a->assembled, PS_EINTERNAL, "amg_matvec before amg_assemble");
  if (!a->op_current) {
    if (a->Aop) HYPRE_IJMatrixDestroy(a->Aop);
    ij_create(a, &a->Aop);
    a->op_current = 1;
  }
  HYPRE_ParCSRMatrix A;
  HYPRE_IJMatrixGetObject(a->Aop, (void **)&A);
  vec_set(a, a->vb, x);
  HYPRE_ParCSRMatrixMatvec(1.0, A, a->pb, 0.0, a->px);
  vec_get(a, a->vx, y);
  return PS_OK;
}

void amg_get_stats(const amg *a, amg_stats *s)
{
  s->rows = a->rows_g;
  s->nnz = a->nnz_g;
  s->setups = a->setups;
  s->setup_seconds = a->setup_s;
  s->base_its = a->base_its;
}

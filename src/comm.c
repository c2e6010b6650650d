/* comm.c: the communication trace, localize/globalize and the wrapped reductions.
 * The only file with point-to-point MPI. Every exchange posts all receives, then all
 * sends, then one MPI_Waitall; unpacking walks neighbours in ascending rank order. A list
 * that is empty (the shared nodes of a pair of ranks are often all owned by one of them, so
 * one direction of each exchange carries nothing) posts no message: both sides know its
 * length from the trace. */
#include "comm.h"
#include "error.h"
#include "timing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { TAG_TRACE_COUNT = 901, TAG_TRACE_IDS = 902, TAG_LOCALIZE = 903, TAG_GLOBALIZE = 904,
       TAG_SUM = 905, TAG_SUM_HUB = 906 };

static int cmp_int(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

/* Sort local indices of one neighbour's list by their global node index. */
static const gidx *sort_gnode;
static int cmp_by_gnode(const void *a, const void *b)
{
  gidx x = sort_gnode[*(const lidx *)a], y = sort_gnode[*(const lidx *)b];
  return (x > y) - (x < y);
}

/* The slot of rank q in the ascending neighbour list nbr[0 .. n), or -1. */
static int slot_of_rank(const int *nbr, int n, int q)
{
  int lo = 0, hi = n - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    if (nbr[mid] == q) return mid;
    if (nbr[mid] < q) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

static int nbr_slot(const comm_trace *t, int q) { return slot_of_rank(t->nbr, t->nnbr, q); }

/* The distinct ranks of r[0 .. n) (sorted in place), ascending, into *out (the count returned). */
static int distinct_ranks(int *r, lidx n, int **out)
{
  qsort(r, (size_t)n, sizeof *r, cmp_int);
  int k = 0;
  for (lidx i = 0; i < n; i++)
    if (k == 0 || r[k - 1] != r[i]) r[k++] = r[i];
  *out = ps_malloc((size_t)(k + 1) * sizeof **out);
  memcpy(*out, r, (size_t)k * sizeof **out);
  return k;
}

/* Whether every neighbour pair agrees on a set of lists (collective): to neighbour s this
 * rank sends the global ids out[optr[s] .. optr[s+1]), and what neighbour s sends it must be
 * exactly expect[eptr[s] .. eptr[s+1]), counts first, then the ids. */
static int lists_agree(MPI_Comm comm, int nnbr, const int *nbr, const lidx *optr, const gidx *out,
                       const lidx *eptr, const gidx *expect)
{
  long long *cnt_out = ps_malloc((size_t)(nnbr + 1) * sizeof *cnt_out);
  long long *cnt_in = ps_malloc((size_t)(nnbr + 1) * sizeof *cnt_in);
  gidx *ids_in = ps_malloc((size_t)(eptr[nnbr] + 1) * sizeof *ids_in);
  MPI_Request *rq = ps_malloc((size_t)(2 * nnbr + 1) * sizeof *rq);
  int nr = 0;
  for (int s = 0; s < nnbr; s++) {
    cnt_out[s] = optr[s + 1] - optr[s];
    MPI_Irecv(&cnt_in[s], 1, MPI_LONG_LONG, nbr[s], TAG_TRACE_COUNT, comm, &rq[nr++]);
  }
  for (int s = 0; s < nnbr; s++)
    MPI_Isend(&cnt_out[s], 1, MPI_LONG_LONG, nbr[s], TAG_TRACE_COUNT, comm, &rq[nr++]);
  MPI_Waitall(nr, rq, MPI_STATUSES_IGNORE);
  int bad = 0, anybad = 0;
  for (int s = 0; s < nnbr; s++)
    if (cnt_in[s] != eptr[s + 1] - eptr[s]) bad = 1;
  MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, comm);
  if (!anybad) {
    nr = 0;
    for (int s = 0; s < nnbr; s++)
      MPI_Irecv(ids_in + eptr[s], (int)(eptr[s + 1] - eptr[s]), MPI_INT64_T, nbr[s], TAG_TRACE_IDS,
                comm, &rq[nr++]);
    for (int s = 0; s < nnbr; s++)
      MPI_Isend(out + optr[s], (int)(optr[s + 1] - optr[s]), MPI_INT64_T, nbr[s], TAG_TRACE_IDS,
                comm, &rq[nr++]);
    MPI_Waitall(nr, rq, MPI_STATUSES_IGNORE);
    for (lidx k = 0; k < eptr[nnbr]; k++)
      if (ids_in[k] != expect[k]) bad = 1;
    MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, comm);
  }
  free(cnt_out); free(cnt_in); free(ids_in); free(rq);
  return !anybad;
}

int comm_trace_create(MPI_Comm comm, lidx nown, lidx nloc, const gidx *gnode,
                      const int *ghost_owner, const lidx *own_ranks_ptr,
                      const int *own_ranks, int ncomp_max, comm_trace **out)
{
  comm_trace *t = ps_calloc(1, sizeof *t);
  t->comm = comm;
  MPI_Comm_rank(comm, &t->rank);
  MPI_Comm_size(comm, &t->nranks);
  t->ncomp_max = ncomp_max;

  /* neighbours: owners of my ghosts and ranks that ghost my owned nodes */
  lidx nghost = nloc - nown, ntouch = own_ranks_ptr[nown];
  int *cand = ps_malloc((size_t)(nghost + ntouch) * sizeof *cand);
  lidx nc = 0;
  for (lidx g = 0; g < nghost; g++) cand[nc++] = ghost_owner[g];
  for (lidx k = 0; k < ntouch; k++) cand[nc++] = own_ranks[k];
  t->nnbr = distinct_ranks(cand, nc, &t->nbr);
  free(cand);

  /* counts per neighbour, then CSR fill */
  t->send_ptr = ps_calloc((size_t)t->nnbr + 1, sizeof *t->send_ptr);
  t->recv_ptr = ps_calloc((size_t)t->nnbr + 1, sizeof *t->recv_ptr);
  for (lidx g = 0; g < nghost; g++) t->recv_ptr[nbr_slot(t, ghost_owner[g]) + 1]++;
  for (lidx k = 0; k < ntouch; k++) t->send_ptr[nbr_slot(t, own_ranks[k]) + 1]++;
  for (int s = 0; s < t->nnbr; s++) {
    t->recv_ptr[s + 1] += t->recv_ptr[s];
    t->send_ptr[s + 1] += t->send_ptr[s];
  }
  t->recv_idx = ps_malloc((size_t)t->recv_ptr[t->nnbr] * sizeof *t->recv_idx);
  t->send_idx = ps_malloc((size_t)t->send_ptr[t->nnbr] * sizeof *t->send_idx);
  lidx *fill = ps_malloc((size_t)(t->nnbr + 1) * sizeof *fill);
  memcpy(fill, t->recv_ptr, (size_t)t->nnbr * sizeof *fill);
  for (lidx g = 0; g < nghost; g++) t->recv_idx[fill[nbr_slot(t, ghost_owner[g])]++] = nown + g;
  memcpy(fill, t->send_ptr, (size_t)t->nnbr * sizeof *fill);
  for (lidx n = 0; n < nown; n++)
    for (lidx k = own_ranks_ptr[n]; k < own_ranks_ptr[n + 1]; k++)
      t->send_idx[fill[nbr_slot(t, own_ranks[k])]++] = n;
  free(fill);
  sort_gnode = gnode;
  for (int s = 0; s < t->nnbr; s++) {
    qsort(t->recv_idx + t->recv_ptr[s], (size_t)(t->recv_ptr[s + 1] - t->recv_ptr[s]),
          sizeof(lidx), cmp_by_gnode);
    qsort(t->send_idx + t->send_ptr[s], (size_t)(t->send_ptr[s + 1] - t->send_ptr[s]),
          sizeof(lidx), cmp_by_gnode);
  }

  /* Both sides must agree: what I receive from q is exactly what q sends me (HPCG's set-up
   * check): my receive lists' global ids go out, and must be what my send lists hold */
  lidx nsend = t->send_ptr[t->nnbr], nrecv = t->recv_ptr[t->nnbr];
  gidx *ids_r = ps_malloc((size_t)(nrecv + 1) * sizeof *ids_r);
  gidx *ids_s = ps_malloc((size_t)(nsend + 1) * sizeof *ids_s);
  for (lidx k = 0; k < nrecv; k++) ids_r[k] = gnode[t->recv_idx[k]];
  for (lidx k = 0; k < nsend; k++) ids_s[k] = gnode[t->send_idx[k]];
  const int agree = lists_agree(comm, t->nnbr, t->nbr, t->recv_ptr, ids_r, t->send_ptr, ids_s);
  free(ids_r); free(ids_s);
  if (!agree) {
    comm_trace_destroy(&t);
    return ps_error(PS_EINTERNAL, "internal error: communication trace lists disagree between ranks");
  }

  t->sbuf = ps_malloc((size_t)(nsend * ncomp_max + 1) * sizeof(real));
  t->rbuf = ps_malloc((size_t)(nrecv * ncomp_max + 1) * sizeof(real));
  t->req = ps_malloc((size_t)(2 * t->nnbr + 1) * sizeof *t->req);
  *out = t;
  return PS_OK;
}

static void sum_free(struct comm_sum_s *p);

void comm_trace_destroy(comm_trace **tp)
{
  comm_trace *t = *tp;
  if (!t) return;
  free(t->nbr); free(t->send_ptr); free(t->send_idx); free(t->recv_ptr); free(t->recv_idx);
  free(t->sbuf); free(t->rbuf); free(t->req);
  sum_free(t->sum);
  free(t);
  *tp = NULL;
}

/* The persistent buffers hold ncomp_max components per node: more is a caller's bug, and
 * writing past them would corrupt memory silently, so stop loudly. */
static void check_ncomp(const comm_trace *t, int ncomp)
{
  if (ncomp < 1 || ncomp > t->ncomp_max) {
    fprintf(stderr, "parasol: internal error: exchange of %d components (trace sized for %d)\n",
            ncomp, t->ncomp_max);
    MPI_Abort(t->comm, PS_EINTERNAL);
  }
}

/* One halo exchange with the neighbours nbr[0 .. nnbr): values v at the nodes of the pack
 * lists (pptr/pidx, per neighbour) go out from pbuf; what comes in lands in ubuf in the
 * unpack lists' layout (uptr). localize packs the send lists into sbuf and receives into
 * rbuf; globalize the other way round; comm_sum's rounds have lists of their own. */
static void exchange(comm_trace *t, int nnbr, const int *nbr, MPI_Request *req, const real *v,
                     int ncomp, const lidx *pptr, const lidx *pidx, real *pbuf, const lidx *uptr,
                     real *ubuf, int tag)
{
  int nr = 0;
  for (int s = 0; s < nnbr; s++) {
    int cnt = (int)(uptr[s + 1] - uptr[s]) * ncomp;
    if (cnt == 0) continue;
    MPI_Irecv(ubuf + (size_t)uptr[s] * ncomp, cnt, MPI_DOUBLE, nbr[s], tag, t->comm, &req[nr++]);
  }
  for (int s = 0; s < nnbr; s++) {
    int cnt = (int)(pptr[s + 1] - pptr[s]) * ncomp;
    if (cnt == 0) continue;
    real *b = pbuf + (size_t)pptr[s] * ncomp;
    for (lidx k = pptr[s]; k < pptr[s + 1]; k++)
      for (int c = 0; c < ncomp; c++) *b++ = v[(size_t)pidx[k] * ncomp + c];
    MPI_Isend(pbuf + (size_t)pptr[s] * ncomp, cnt, MPI_DOUBLE, nbr[s], tag, t->comm, &req[nr++]);
    t->messages++;
    t->bytes += (long long)cnt * (long long)sizeof(real);
  }
  timing_wait_begin();
  MPI_Waitall(nr, req, MPI_STATUSES_IGNORE);
  timing_wait_end();
}

void comm_localize(comm_trace *t, real *v, int ncomp)
{
  check_ncomp(t, ncomp);
  if (t->nnbr == 0) return;
  exchange(t, t->nnbr, t->nbr, t->req, v, ncomp, t->send_ptr, t->send_idx, t->sbuf, t->recv_ptr, t->rbuf,
           TAG_LOCALIZE);
  for (lidx k = 0; k < t->recv_ptr[t->nnbr]; k++)
    for (int c = 0; c < ncomp; c++) v[(size_t)t->recv_idx[k] * ncomp + c] = t->rbuf[(size_t)k * ncomp + c];
}

void comm_globalize(comm_trace *t, real *v, int ncomp)
{
  check_ncomp(t, ncomp);
  if (t->nnbr == 0) return;
  /* ghosts send their partial sums; owners receive into the send-list layout */
  exchange(t, t->nnbr, t->nbr, t->req, v, ncomp, t->recv_ptr, t->recv_idx, t->rbuf, t->send_ptr, t->sbuf,
           TAG_GLOBALIZE);
  /* fixed order: neighbours ascending, then list order */
  for (lidx k = 0; k < t->send_ptr[t->nnbr]; k++)
    for (int c = 0; c < ncomp; c++) v[(size_t)t->send_idx[k] * ncomp + c] += t->sbuf[(size_t)k * ncomp + c];
}

/* ---------- the interface sum (comm_sum) ---------- */

struct comm_sum_s {
  int nnbr, *nbr;                  /* round 1: every rank this one sends to or receives from */
  lidx *sptr, *sidx;               /* per neighbour: local nodes whose partial goes to it */
  lidx *rptr;                      /* per neighbour: where its values land in rbuf */
  lidx nnode, *node, *tptr, *term; /* the nodes totalled here; node k's terms are
                                      term[tptr[k] .. tptr[k+1]): -1 this rank's own value,
                                      j >= 0 the j-th value received in round 1 */
  int nnbr2, *nbr2;                /* round 2: the hubs' totals, owner -> holders */
  lidx *s2ptr, *s2idx, *r2ptr, *r2idx;
  real *sbuf, *rbuf, *sbuf2, *rbuf2;
  MPI_Request *req;                /* 2 max(nnbr, nnbr2) */
  int ncomp_max;
};

static void sum_free(struct comm_sum_s *p)
{
  if (!p) return;
  free(p->nbr); free(p->sptr); free(p->sidx); free(p->rptr);
  free(p->node); free(p->tptr); free(p->term);
  free(p->nbr2); free(p->s2ptr); free(p->s2idx); free(p->r2ptr); free(p->r2idx);
  free(p->sbuf); free(p->rbuf); free(p->sbuf2); free(p->rbuf2); free(p->req);
  free(p);
}

/* One entry of a neighbour's list: its slot, section (0: the shared nodes summed directly,
 * 1: hubs), global id, local node and the index of the neighbour in the node's holders. */
typedef struct { int s, sec; gidx g; lidx l, h; } sum_ent;

static int cmp_sum_ent(const void *a, const void *b)
{
  const sum_ent *x = a, *y = b;
  if (x->s != y->s) return (x->s > y->s) - (x->s < y->s);
  if (x->sec != y->sec) return x->sec - y->sec;
  return (x->g > y->g) - (x->g < y->g);
}

/* Entries e[0 .. n) into CSR over neighbours (sorted by slot, section, global id): ptr and,
 * if idx, the local nodes; pos[e's h] = its position, if pos. gids[k]: the ids in order. */
static void sum_lists(sum_ent *e, lidx n, int nnbr, lidx **ptr, lidx **idx, lidx *pos, gidx **gids)
{
  qsort(e, (size_t)n, sizeof *e, cmp_sum_ent);
  *ptr = ps_calloc((size_t)nnbr + 1, sizeof **ptr);
  if (idx) *idx = ps_malloc((size_t)(n + 1) * sizeof **idx);
  *gids = ps_malloc((size_t)(n + 1) * sizeof **gids);
  for (lidx k = 0; k < n; k++) {
    (*ptr)[e[k].s + 1]++;
    if (idx) (*idx)[k] = e[k].l;
    if (pos) pos[e[k].h] = k;
    (*gids)[k] = e[k].g;
  }
  for (int s = 0; s < nnbr; s++) (*ptr)[s + 1] += (*ptr)[s];
}

int comm_sum_create(comm_trace *t, lidx nloc, const gidx *gnode, const lidx *hptr,
                    const int *hold, const int *owner, int direct_max)
{
  const int me = t->rank;
  struct comm_sum_s *p = ps_calloc(1, sizeof *p);
  p->ncomp_max = t->ncomp_max;
  const lidx nh = hptr[nloc];
  /* round 1: shared nodes with at most direct_max holders go to every other holder; a hub's
   * partials go to its owner; the owner receives them from every other holder */
  int *cand = ps_malloc((size_t)(nh + 1) * sizeof *cand);
  lidx nc = 0;
  for (lidx l = 0; l < nloc; l++) {
    const lidx h = hptr[l + 1] - hptr[l];
    if (h < 2) continue;
    if (h <= direct_max || owner[l] == me) {
      for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
        if (hold[k] != me) cand[nc++] = hold[k];
    } else {
      cand[nc++] = owner[l];
    }
  }
  p->nnbr = distinct_ranks(cand, nc, &p->nbr);
  sum_ent *se = ps_malloc((size_t)(nh + 1) * sizeof *se), *re = ps_malloc((size_t)(nh + 1) * sizeof *re);
  lidx ns = 0, nr = 0;
  for (lidx l = 0; l < nloc; l++) {
    const lidx h = hptr[l + 1] - hptr[l];
    if (h < 2) continue;
    const int direct = h <= direct_max;
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++) {
      const int q = hold[k];
      if (q == me) continue;
      const int s = slot_of_rank(p->nbr, p->nnbr, q);
      if (direct || owner[l] == me) re[nr++] = (sum_ent){s, !direct, gnode[l], l, k};
      if (direct || owner[l] == q) se[ns++] = (sum_ent){s, !direct, gnode[l], l, k};
    }
  }
  lidx *pos = ps_malloc((size_t)(nh + 1) * sizeof *pos);
  gidx *sg, *rg;
  sum_lists(se, ns, p->nnbr, &p->sptr, &p->sidx, NULL, &sg);
  sum_lists(re, nr, p->nnbr, &p->rptr, NULL, pos, &rg);
  int agree = lists_agree(t->comm, p->nnbr, p->nbr, p->sptr, sg, p->rptr, rg);
  free(sg); free(rg);

  /* the sum program: the direct nodes and the hubs this rank owns; the owner's partial
   * first, then the other holders' by ascending rank (globalize's order on the owner) */
  p->tptr = ps_calloc((size_t)nloc + 1, sizeof *p->tptr);
  p->node = ps_malloc((size_t)(nloc + 1) * sizeof *p->node);
  p->term = ps_malloc((size_t)(nh + 1) * sizeof *p->term);
  lidx nt = 0;
  for (lidx l = 0; l < nloc; l++) {
    const lidx h = hptr[l + 1] - hptr[l];
    if (h < 2 || (h > direct_max && owner[l] != me)) continue;
    p->node[p->nnode] = l;
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
      if (hold[k] == owner[l]) p->term[nt++] = hold[k] == me ? -1 : pos[k];
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
      if (hold[k] != owner[l]) p->term[nt++] = hold[k] == me ? -1 : pos[k];
    p->tptr[++p->nnode] = nt;
  }

  /* round 2: the owner of a hub sends its total to every other holder */
  nc = 0;
  for (lidx l = 0; l < nloc; l++) {
    const lidx h = hptr[l + 1] - hptr[l];
    if (h <= direct_max) continue;
    if (owner[l] != me) { cand[nc++] = owner[l]; continue; }
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
      if (hold[k] != me) cand[nc++] = hold[k];
  }
  p->nnbr2 = distinct_ranks(cand, nc, &p->nbr2);
  ns = nr = 0;
  for (lidx l = 0; l < nloc; l++) {
    const lidx h = hptr[l + 1] - hptr[l];
    if (h <= direct_max) continue;
    if (owner[l] != me) {
      re[nr++] = (sum_ent){slot_of_rank(p->nbr2, p->nnbr2, owner[l]), 1, gnode[l], l, 0};
      continue;
    }
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
      if (hold[k] != me) se[ns++] = (sum_ent){slot_of_rank(p->nbr2, p->nnbr2, hold[k]), 1, gnode[l], l, k};
  }
  sum_lists(se, ns, p->nnbr2, &p->s2ptr, &p->s2idx, NULL, &sg);
  sum_lists(re, nr, p->nnbr2, &p->r2ptr, &p->r2idx, NULL, &rg);
  agree &= lists_agree(t->comm, p->nnbr2, p->nbr2, p->s2ptr, sg, p->r2ptr, rg);
  free(sg); free(rg); free(se); free(re); free(pos); free(cand);

  const size_t nc1 = (size_t)t->ncomp_max;
  p->sbuf = ps_malloc(((size_t)p->sptr[p->nnbr] * nc1 + 1) * sizeof(real));
  p->rbuf = ps_malloc(((size_t)p->rptr[p->nnbr] * nc1 + 1) * sizeof(real));
  p->sbuf2 = ps_malloc(((size_t)p->s2ptr[p->nnbr2] * nc1 + 1) * sizeof(real));
  p->rbuf2 = ps_malloc(((size_t)p->r2ptr[p->nnbr2] * nc1 + 1) * sizeof(real));
  p->req = ps_malloc((size_t)(2 * (p->nnbr > p->nnbr2 ? p->nnbr : p->nnbr2) + 1) * sizeof *p->req);
  if (!agree) {
    sum_free(p);
    return ps_error(PS_EINTERNAL, "internal error: interface-sum lists disagree between ranks");
  }
  sum_free(t->sum);
  t->sum = p;
  return PS_OK;
}

void comm_sum(comm_trace *t, real *v, int ncomp)
{
  check_ncomp(t, ncomp);
  struct comm_sum_s *p = t->sum;
  if (!p || p->nnbr == 0) return;
  exchange(t, p->nnbr, p->nbr, p->req, v, ncomp, p->sptr, p->sidx, p->sbuf, p->rptr, p->rbuf, TAG_SUM);
  for (lidx k = 0; k < p->nnode; k++) {
    real *x = v + (size_t)p->node[k] * ncomp;
    const lidx *tm = p->term + p->tptr[k], nt = p->tptr[k + 1] - p->tptr[k];
    for (int c = 0; c < ncomp; c++) {
      real acc = tm[0] < 0 ? x[c] : p->rbuf[(size_t)tm[0] * ncomp + c];
      for (lidx j = 1; j < nt; j++) acc += tm[j] < 0 ? x[c] : p->rbuf[(size_t)tm[j] * ncomp + c];
      x[c] = acc;
    }
  }
  if (p->nnbr2 == 0) return;
  exchange(t, p->nnbr2, p->nbr2, p->req, v, ncomp, p->s2ptr, p->s2idx, p->sbuf2, p->r2ptr, p->rbuf2,
           TAG_SUM_HUB);
  for (lidx k = 0; k < p->r2ptr[p->nnbr2]; k++)
    for (int c = 0; c < ncomp; c++) v[(size_t)p->r2idx[k] * ncomp + c] = p->rbuf2[(size_t)k * ncomp + c];
}

void comm_allreduce_sum(comm_trace *t, real *x, int n)
{
  if (t->nranks == 1) return;
  timing_wait_begin();
  MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_SUM, t->comm);
  timing_wait_end();
}

void comm_allreduce_max(comm_trace *t, real *x, int n)
{
  if (t->nranks == 1) return;
  timing_wait_begin();
  MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_MAX, t->comm);
  timing_wait_end();
}

int comm_allreduce_int_max(comm_trace *t, int x)
{
  if (t->nranks == 1) return x;
  timing_wait_begin();
  MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_INT, MPI_MAX, t->comm);
  timing_wait_end();
  return x;
}

int comm_allreduce_int_sum(comm_trace *t, int x)
{
  if (t->nranks == 1) return x;
  timing_wait_begin();
  MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_INT, MPI_SUM, t->comm);
  timing_wait_end();
  return x;
}

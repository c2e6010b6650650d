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

enum { TAG_TRACE_COUNT = 901, TAG_TRACE_IDS = 902, TAG_LOCALIZE = 903, TAG_GLOBALIZE = 904 };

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

static int nbr_slot(const comm_trace *t, int q)
{
  int lo = 0, hi = t->nnbr - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    if (t->nbr[mid] == q) return mid;
    if (t->nbr[mid] < q) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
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
  qsort(cand, (size_t)nc, sizeof *cand, cmp_int);
  t->nbr = ps_malloc((size_t)(nc ? nc : 1) * sizeof *t->nbr);
  for (lidx k = 0; k < nc; k++)
    if (t->nnbr == 0 || t->nbr[t->nnbr - 1] != cand[k]) t->nbr[t->nnbr++] = cand[k];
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

  /* Both sides must agree: what I receive from q is exactly what q sends me. Exchange
   * the global ids of every list and compare (HPCG's set-up check). */
  lidx nsend = t->send_ptr[t->nnbr], nrecv = t->recv_ptr[t->nnbr];
  long long *cnt_out = ps_malloc((size_t)(t->nnbr + 1) * sizeof *cnt_out);
  long long *cnt_in = ps_malloc((size_t)(t->nnbr + 1) * sizeof *cnt_in);
  gidx *ids_out = ps_malloc((size_t)(nrecv + 1) * sizeof *ids_out);
  gidx *ids_in = ps_malloc((size_t)(nsend + 1) * sizeof *ids_in);
  MPI_Request *rq = ps_malloc((size_t)(4 * t->nnbr + 1) * sizeof *rq);
  int nr = 0;
  for (int s = 0; s < t->nnbr; s++) {
    cnt_out[s] = t->recv_ptr[s + 1] - t->recv_ptr[s];
    MPI_Irecv(&cnt_in[s], 1, MPI_LONG_LONG, t->nbr[s], TAG_TRACE_COUNT, comm, &rq[nr++]);
  }
  for (int s = 0; s < t->nnbr; s++)
    MPI_Isend(&cnt_out[s], 1, MPI_LONG_LONG, t->nbr[s], TAG_TRACE_COUNT, comm, &rq[nr++]);
  MPI_Waitall(nr, rq, MPI_STATUSES_IGNORE);
  int bad = 0;
  for (int s = 0; s < t->nnbr; s++)
    if (cnt_in[s] != t->send_ptr[s + 1] - t->send_ptr[s]) bad = 1;
  int anybad = 0;
  MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, comm);
  if (!anybad) {
    nr = 0;
    for (lidx k = 0; k < nrecv; k++) ids_out[k] = gnode[t->recv_idx[k]];
    for (int s = 0; s < t->nnbr; s++)
      MPI_Irecv(ids_in + t->send_ptr[s], (int)(t->send_ptr[s + 1] - t->send_ptr[s]), MPI_INT64_T,
                t->nbr[s], TAG_TRACE_IDS, comm, &rq[nr++]);
    for (int s = 0; s < t->nnbr; s++)
      MPI_Isend(ids_out + t->recv_ptr[s], (int)(t->recv_ptr[s + 1] - t->recv_ptr[s]), MPI_INT64_T,
                t->nbr[s], TAG_TRACE_IDS, comm, &rq[nr++]);
    MPI_Waitall(nr, rq, MPI_STATUSES_IGNORE);
    for (lidx k = 0; k < nsend; k++)
      if (ids_in[k] != gnode[t->send_idx[k]]) bad = 1;
    MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, comm);
  }
  free(cnt_out); free(cnt_in); free(ids_out); free(ids_in); free(rq);
  if (anybad) {
    comm_trace_destroy(&t);
    return ps_error(PS_EINTERNAL, "internal error: communication trace lists disagree between ranks");
  }

  t->sbuf = ps_malloc((size_t)(nsend * ncomp_max + 1) * sizeof(real));
  t->rbuf = ps_malloc((size_t)(nrecv * ncomp_max + 1) * sizeof(real));
  t->req = ps_malloc((size_t)(2 * t->nnbr + 1) * sizeof *t->req);
  *out = t;
  return PS_OK;
}

void comm_trace_destroy(comm_trace **tp)
{
  comm_trace *t = *tp;
  if (!t) return;
  free(t->nbr); free(t->send_ptr); free(t->send_idx); free(t->recv_ptr); free(t->recv_idx);
  free(t->sbuf); free(t->rbuf); free(t->req);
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

/* One halo exchange: values v at the nodes of the pack lists (pptr/pidx, per neighbour) go
 * out from pbuf; what comes in lands in ubuf in the unpack lists' layout (uptr). localize
 * packs the send lists into sbuf and receives into rbuf; globalize the other way round. */
static void exchange(comm_trace *t, const real *v, int ncomp, const lidx *pptr, const lidx *pidx,
                     real *pbuf, const lidx *uptr, real *ubuf, int tag)
{
  int nr = 0;
  for (int s = 0; s < t->nnbr; s++) {
    int cnt = (int)(uptr[s + 1] - uptr[s]) * ncomp;
    if (cnt == 0) continue;
    MPI_Irecv(ubuf + (size_t)uptr[s] * ncomp, cnt, MPI_DOUBLE, t->nbr[s], tag, t->comm, &t->req[nr++]);
  }
  for (int s = 0; s < t->nnbr; s++) {
    int cnt = (int)(pptr[s + 1] - pptr[s]) * ncomp;
    if (cnt == 0) continue;
    real *b = pbuf + (size_t)pptr[s] * ncomp;
    for (lidx k = pptr[s]; k < pptr[s + 1]; k++)
      for (int c = 0; c < ncomp; c++) *b++ = v[(size_t)pidx[k] * ncomp + c];
    MPI_Isend(pbuf + (size_t)pptr[s] * ncomp, cnt, MPI_DOUBLE, t->nbr[s], tag, t->comm, &t->req[nr++]);
    t->messages++;
    t->bytes += (long long)cnt * (long long)sizeof(real);
  }
  timing_wait_begin();
  MPI_Waitall(nr, t->req, MPI_STATUSES_IGNORE);
  timing_wait_end();
}

void comm_localize(comm_trace *t, real *v, int ncomp)
{
  check_ncomp(t, ncomp);
  if (t->nnbr == 0) return;
  exchange(t, v, ncomp, t->send_ptr, t->send_idx, t->sbuf, t->recv_ptr, t->rbuf, TAG_LOCALIZE);
  for (lidx k = 0; k < t->recv_ptr[t->nnbr]; k++)
    for (int c = 0; c < ncomp; c++) v[(size_t)t->recv_idx[k] * ncomp + c] = t->rbuf[(size_t)k * ncomp + c];
}

void comm_globalize(comm_trace *t, real *v, int ncomp)
{
  check_ncomp(t, ncomp);
  if (t->nnbr == 0) return;
  /* ghosts send their partial sums; owners receive into the send-list layout */
  exchange(t, v, ncomp, t->recv_ptr, t->recv_idx, t->rbuf, t->send_ptr, t->sbuf, TAG_GLOBALIZE);
  /* fixed order: neighbours ascending, then list order */
  for (lidx k = 0; k < t->send_ptr[t->nnbr]; k++)
    for (int c = 0; c < ncomp; c++) v[(size_t)t->send_idx[k] * ncomp + c] += t->sbuf[(size_t)k * ncomp + c];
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

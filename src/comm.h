/* comm.h: the communication trace between element mode and system mode (DESIGN §3, §5).
 *
 * Local node numbering on every rank: owned nodes first [0, nown), then ghosts
 * [nown, nloc). An element-mode vector has ncomp*nloc entries; its first ncomp*nown
 * entries are the system-mode vector. The trace lists, per neighbour rank and sorted
 * by global node index:
 *   send[q]: owned nodes that rank q ghosts      (localize sends these, globalize adds into them)
 *   recv[q]: ghost nodes that rank q owns        (localize fills these, globalize sends them)
 * comm.c holds every point-to-point MPI call of parasol.
 */
#ifndef PARASOL_COMM_H
#define PARASOL_COMM_H

#include <mpi.h>
#include "types.h"

typedef struct {
  MPI_Comm comm;
  int rank, nranks;
  int nnbr;            /* neighbour ranks, ascending */
  int *nbr;
  lidx *send_ptr, *send_idx;  /* CSR over neighbours: local indices of owned nodes */
  lidx *recv_ptr, *recv_idx;  /* CSR over neighbours: local indices of ghost nodes */
  real *sbuf, *rbuf;          /* persistent buffers, sized for ncomp_max components */
  int ncomp_max;
  MPI_Request *req;
  long long messages, bytes;  /* counters of every exchange so far */
} comm_trace;

/* Build the trace. gnode[nloc]: global node index of each local node (owned first);
 * ghost_owner[nloc-nown]: owner rank of each ghost; touching ranks of each owned node
 * are given as CSR own_ranks_ptr[nown+1] / own_ranks (excluding this rank).
 * Collective; checks both sides agree (counts and global ids) and returns PS_EINTERNAL
 * with a message if not. */
int comm_trace_create(MPI_Comm comm, lidx nown, lidx nloc, const gidx *gnode,
                      const int *ghost_owner, const lidx *own_ranks_ptr,
                      const int *own_ranks, int ncomp_max, comm_trace **t);
void comm_trace_destroy(comm_trace **t);

/* owner values -> ghost copies (system -> element mode), ncomp values per node. */
void comm_localize(comm_trace *t, real *v, int ncomp);
/* ghost partial sums -> added into owners (element -> system mode), neighbours summed
 * in ascending rank order so the result is independent of message arrival order. */
void comm_globalize(comm_trace *t, real *v, int ncomp);

/* Wrapped reductions: time spent waiting is carved out of the CPU phases. */
void comm_allreduce_sum(comm_trace *t, real *x, int n);
void comm_allreduce_max(comm_trace *t, real *x, int n);
int comm_allreduce_int_max(comm_trace *t, int x);
int comm_allreduce_int_sum(comm_trace *t, int x);

#endif

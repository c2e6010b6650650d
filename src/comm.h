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
  struct comm_sum_s *sum;     /* the interface sum's lists (comm_sum_create), NULL before */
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

/* The interface sum: element mode -> element mode in one exchange where globalize and
 * localize take two. v holds each holder's partial values at its local nodes (a product of
 * its own elements); afterwards every rank holding a node has the same total of all the
 * holders' partials, added in globalize's order (the owner's partial, then the other
 * holders' by ascending rank): the owner has globalize's bits and every copy the owner's.
 * A node held by at most direct_max ranks is summed by each holder from the partials the
 * holders send one another; a node held by more (a hub: a confluence of lines) goes through
 * its owner, which sends the total back in a second round that only the hubs' holders
 * take part in. The lists are built once (comm_sum_create). */
/* Nodes held by more ranks go through their owner (PARASOL_SUM_DIRECT overrides): a
 * direct sum among h holders costs h (h - 1) messages where the owner's route costs 2 (h - 1). */
#define COMM_SUM_DIRECT_MAX 4
/* holders of local node l: hold[hptr[l] .. hptr[l+1]), ascending, this rank included;
 * owner[l] the owner rank of local node l. Collective: checks both sides agree. */
int comm_sum_create(comm_trace *t, lidx nloc, const gidx *gnode, const lidx *hptr,
                    const int *hold, const int *owner, int direct_max);
void comm_sum(comm_trace *t, real *v, int ncomp);

/* Wrapped reductions: time spent waiting is carved out of the CPU phases. */
void comm_allreduce_sum(comm_trace *t, real *x, int n);
void comm_allreduce_max(comm_trace *t, real *x, int n);
int comm_allreduce_int_max(comm_trace *t, int x);
int comm_allreduce_int_sum(comm_trace *t, int x);

#endif

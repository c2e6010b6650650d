/* topo.h: the machine as hwloc sees it, the part of it this rank may run on, OpenMP thread
 * binding and the one-line topology summary of the run header (DESIGN §5, issue 6).
 *
 *   topo *t;
 *   CALL(topo_create(&t, NULL));                 NULL: this machine; or a synthetic string
 *   int nt = topo_default_threads(t);            OMP_NUM_THREADS, else cores of this rank
 *   if (bind) topo_bind_threads(t, nt, note, sizeof note);
 *   topo_summary(t, ranks_on_node, nt, bind, line, sizeof line);
 *   if (topo_warning(t, ranks_on_node, nt, warn, sizeof warn)) fprintf(stderr, "%s\n", warn);
 *   topo_destroy(&t);
 *
 * "ranks" is the number of ranks sharing this machine (MPI_COMM_TYPE_SHARED size): with a
 * single node that is the world size.
 */
#ifndef PARASOL_TOPO_H
#define PARASOL_TOPO_H

#include <stddef.h>

typedef struct topo topo;

typedef struct {
  int packages, numa, cores, pus;
} topo_counts;

/* Load this machine's topology (synthetic NULL), or a synthetic one such as
 * "pack:2 core:4 pu:2" (hwloc_topology_set_synthetic; tests, what-if summaries). The rank's
 * cpuset is its current binding (hwloc_get_cpubind), or the whole machine for a synthetic
 * topology or when the binding cannot be read. Errors: PS_EINPUT for a bad synthetic
 * string, PS_EINTERNAL when hwloc fails. */
int topo_create(topo **t, const char *synthetic);
void topo_destroy(topo **t);                  /* frees and sets *t = NULL; NULL is fine */

/* Replace the rank's cpuset by a PU list in hwloc list syntax ("0-3,8"), restricted to the
 * machine. For tests and what-if summaries on synthetic topologies. PS_EINPUT if the list is
 * malformed or selects no PU. */
int topo_set_cpuset(topo *t, const char *pu_list);

void topo_machine(const topo *t, topo_counts *c);    /* the whole machine */
void topo_available(const topo *t, topo_counts *c);  /* objects meeting this rank's cpuset */
int topo_is_synthetic(const topo *t);

/* OMP_NUM_THREADS (its first entry) when set to a positive number, else the cores in this
 * rank's cpuset (at least 1). */
int topo_default_threads(const topo *t);

/* Bind OpenMP thread i (of a team of nthreads) to core i mod C of this rank's cpuset (C
 * cores), one core each while nthreads <= C. Skipped, with a note, when OMP_PLACES or
 * OMP_PROC_BIND is set (libgomp has pinned the threads already: do not fight it) or the
 * topology is synthetic. Returns the number of threads bound (0 when skipped or failed);
 * note (may be NULL) receives one line saying what happened. Call from outside any
 * parallel region. */
int topo_bind_threads(topo *t, int nthreads, char *note, size_t n);

/* One line, e.g. "topology: 1 package, 2 cores, 2 PUs, 1 NUMA node; 2 ranks x 1 thread,
 * 1 core per rank, binding off". bind: 0 off, 1 on (topo_bind_threads called). Returns buf. */
char *topo_summary(const topo *t, int ranks, int threads, int bind, char *buf, size_t n);

/* When ranks x threads exceeds the machine's cores, or threads exceed the cores of this
 * rank's cpuset, writes a warning (with the OMP_WAIT_POLICY=PASSIVE reminder) and returns
 * buf; otherwise returns NULL and leaves buf empty. */
const char *topo_warning(const topo *t, int ranks, int threads, char *buf, size_t n);

#endif

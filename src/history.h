/* history.h: *NODE PRINT histories — OUT/history-SET.csv, header time,node,u1,u2,u3,
 * one row per node of the set per printed increment, %.17g, written by rank 0 from the
 * owners' values (same file, same order for any rank count). */
#ifndef PARASOL_HISTORY_H
#define PARASOL_HISTORY_H

#include <stdio.h>
#include <mpi.h>
#include "model.h"
#include "decomp.h"

typedef struct {
  int nset, freq;
  char path[1024];
  FILE *fp;              /* rank 0 */
  lidx nmine;            /* set positions whose node this rank owns */
  lidx *pos, *lnode;
  gidx nnode;            /* set size */
  int *counts, *displs;  /* rank 0: Gatherv layout */
  real *sendbuf, *recvbuf;
  int *recvpos;
} history_file;

typedef struct {
  int n;
  history_file *f;
} history;

/* Open (truncate, or append when resuming) the history files of print requests
 * prints[n] (model- and step-level merged by the caller). Collective. */
int history_open(MPI_Comm comm, const model *m, const decomp *d, const node_print *prints, int n,
                 const char *outdir, int append, history *h);
/* Write rows for increment number inc (1-based within the step) at time t if due. */
int history_write(MPI_Comm comm, const model *m, history *h, int inc, real t, const real *u, int force);
void history_close(history *h);
/* Rank 0: current size in bytes of each history file (for checkpoints). */
void history_offsets(const history *h, long long *bytes, int max);
/* Rank 0: cut history files of print requests prints[n] back to bytes[k] (restart drops
 * the rows written after the checkpoint). Returns 0 or PS_EINPUT. */
int history_truncate(const model *m, const node_print *prints, int n, const char *outdir,
                     const long long *bytes);

#endif

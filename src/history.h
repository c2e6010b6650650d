/* history.h: *NODE PRINT histories — OUT/history-SET.csv, header time,node then u1,u2,u3
 * (U) and rf1,rf2,rf3 (RF) as the data line asks, one row per node of the set per printed
 * increment, %.17g, written by rank 0 from the owners' values (same file, same order for
 * any rank count). Printed: every FREQUENCY increments, or at the first increment at or past
 * each multiple of TIME INTERVAL in step time (automatic increments land on them). */
#ifndef PARASOL_HISTORY_H
#define PARASOL_HISTORY_H

#include <stdio.h>
#include <mpi.h>
#include "model.h"
#include "decomp.h"

typedef struct {
  int nset, freq;
  real interval, next;   /* TIME INTERVAL and the next step time due (interval > 0) */
  int u, rf;             /* columns: U, RF */
  int nc;                /* values per node gathered: 3 (U or RF) or 6 (both) */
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
/* The first multiple of interval after step time t (HUGE_VAL for interval <= 0); t within
 * 1e-9 of a multiple counts as on it. */
real history_next_time(real t, real interval);
/* Set each TIME INTERVAL file's next due time from step time t (step start or restart). */
void history_schedule(history *h, real t);
/* The earliest next due time of the TIME INTERVAL files (HUGE_VAL if none). */
real history_next(const history *h);
/* Write rows for increment number inc (1-based within the step), step time ts, output time t
 * (the run's), if due (force: always). u displacements, rf reaction forces (system mode,
 * owned dofs; may be NULL when no file asks for RF). */
int history_write(MPI_Comm comm, const model *m, history *h, int inc, real ts, real t, const real *u,
                  const real *rf, int force);
/* Whether some file of h prints RF. */
int history_wants_rf(const history *h);
void history_close(history *h);
/* Rank 0: current size in bytes of each history file (for checkpoints). */
void history_offsets(const history *h, long long *bytes, int max);
/* Rank 0: cut history files of print requests prints[n] back to bytes[k] (restart drops
 * the rows written after the checkpoint). Returns 0 or PS_EINPUT. */
int history_truncate(const model *m, const node_print *prints, int n, const char *outdir,
                     const long long *bytes);

#endif

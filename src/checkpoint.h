/* checkpoint.h: the full state of a run, written atomically, read back by --restart.
 *
 * OUT/checkpoint-NNNNNNNN.bin (N = increments completed in the whole run), the last two
 * kept. Rank 0 gathers the owned nodes' values and writes one file (temporary name,
 * fsync, rename); on restart every rank reads it and keeps its local nodes. A checkpoint
 * from another deck (model fingerprint) or another rank count is refused. */
#ifndef PARASOL_CHECKPOINT_H
#define PARASOL_CHECKPOINT_H

#include <mpi.h>
#include "decomp.h"
#include "model.h"

#define CKPT_MAX_HIST 64

typedef struct {
  int step;                 /* deck step index being run */
  long long inc;            /* increments done in that step */
  real t, dt;               /* step time reached, current increment size */
  int easy;                 /* consecutive easy increments (growth rule) */
  long long total_inc;      /* increments in the whole run (names the file) */
  long long newton, gmres, cutbacks;
  int nframe;               /* VTK frames written so far */
  int nhist;
  long long hist_bytes[CKPT_MAX_HIST]; /* size of each history file of the step at that point */
} ckpt_meta;

/* Fingerprint of the model (geometry, connectivity, types, sections, steps). */
unsigned long long checkpoint_fingerprint(const model *m);

/* Collective. u, v, a: element mode (3*nloc); q: system mode (3*nown). frame_times[nframe]. */
int checkpoint_write(MPI_Comm comm, const char *outdir, const model *m, const decomp *d,
                     const ckpt_meta *meta, const real *frame_times, const real *u, const real *v,
                     const real *a, const real *q, char *written, size_t nwritten);
/* Collective. Fills meta, *frame_times (malloc'ed, nframe entries) and the local values. */
int checkpoint_read(MPI_Comm comm, const char *path, const model *m, const decomp *d,
                    ckpt_meta *meta, real **frame_times, real *u, real *v, real *a, real *q);

#endif

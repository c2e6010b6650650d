/* checkpoint.h: the full state of a run, written atomically, read back by --restart.
 *
 * OUT/checkpoint-NNNNNNNN.bin (N = increments completed in the whole run), the last two
 * kept; a fresh run's first checkpoint and a restart remove those of later increments. Rank 0 gathers the owned nodes' values and writes one file (temporary name,
 * fsync, rename); on restart every rank reads it and keeps its local nodes. The payload is
 * in global node order, so any rank count may resume it: the one that wrote it gives the
 * uninterrupted run's bits, another rank count the same run to the solver's tolerance (the
 * partition changes the order of the sums, as it does in a fresh run).
 *
 * Layout (version 2, native byte order): ckpt_header, then nframe doubles (the frame
 * times), then 12 doubles per global node (u, v, a, q). header.crc is the CRC-32C
 * (Castagnoli) of the header with crc = 0, followed by the payload. A reader refuses,
 * with a message: a file that is not a regular file of exactly header + payload bytes, a
 * wrong magic or version, a checksum that differs, another deck (the fingerprint), and
 * any header field out of its range (writer's ranks in [1, CKPT_MAX_RANKS], step, inc <= total_inc, 0 <= t <= the
 * step time, 0 < dt <= max(step time, dt_max), counters >= 0, nframe, nhist, each
 * history size), non-finite frame times or state values. */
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
  int easy;                 /* growth rule: consecutive easy increments (DIRECT and static
                             * steps); in automatic dynamic steps the Newton count of the last
                             * NEWTON TARGET cut (0: none) */
  long long total_inc;      /* increments in the whole run (names the file) */
  long long newton, gmres, cutbacks;
  int nframe;               /* VTK frames written so far */
  int nhist;                /* histories recorded: the step's first CKPT_MAX_HIST */
  long long hist_bytes[CKPT_MAX_HIST]; /* their sizes then: a restart checks them (history_resume) */
} ckpt_meta;

#define CKPT_MAGIC 0x4b43504c4f534150ULL /* "PASOLPCK" */
#define CKPT_VERSION 3                   /* 1: no checksum, no header_bytes; 2: no BETA or HOURGLASS in the fingerprint */
#define CKPT_MAX_RANKS (1 << 24)         /* a writer's rank count beyond this is a corrupt header */

typedef struct {
  unsigned long long magic, version, fingerprint;
  long long nranks, nnode;
  ckpt_meta meta;
  unsigned long long payload_bytes;  /* 8 * (nframe + 12 nnode) */
  unsigned int header_bytes;         /* sizeof(ckpt_header) */
  unsigned int crc;                  /* CRC-32C of header (crc = 0) + payload */
} ckpt_header;

/* CRC-32C (Castagnoli, reflected polynomial 0x82F63B78) of p[n], continuing from crc
 * (0 to start): checkpoint_crc32c(0, "123456789", 9) = 0xE3069283. */
unsigned int checkpoint_crc32c(unsigned int crc, const void *p, size_t n);
/* Give a whole checkpoint file's bytes b[n] (n >= sizeof(ckpt_header)) the checksum a writer
 * would have given them, in place: for tests and fuzzing that edit a header and want the range
 * checks, not the CRC, to answer. */
void checkpoint_seal(unsigned char *b, size_t n);

/* Fingerprint of what a restart must not change: geometry, connectivity, element types,
 * prestress, materials, sections, sets used by them, model-level boundary conditions,
 * initial velocities, amplitudes, and per step its kind, alpha, increment, time, DIRECT,
 * increment bounds, ERROR TOL, boundary conditions, loads and output requests (*OUTPUT
 * frequency or interval, *NODE PRINT sets, their nodes, order, frequency or interval and
 * variables), model-level output requests too. Solver options (*SOLVER
 * and the command line) are not in it: a restart may change them. */
unsigned long long checkpoint_fingerprint(const model *m);

/* Collective. u, v, a: element mode (3*nloc); q: system mode (3*nown). frame_times[nframe]. */
int checkpoint_write(MPI_Comm comm, const char *outdir, const model *m, const decomp *d,
                     const ckpt_meta *meta, const real *frame_times, const real *u, const real *v,
                     const real *a, const real *q, char *written, size_t nwritten);
/* Rank-local, no MPI call: read and verify path as checkpoint_read does on every rank.
 * On success *meta, *frame_times (nframe) and *vals (12 per global node: u, v, a, q) are
 * filled, the two arrays malloc'ed, and *nranks_written (if not NULL) is the writer's rank
 * count; on failure both arrays are NULL. */
int checkpoint_load(const char *path, const model *m, ckpt_meta *meta, real **frame_times, real **vals,
                    int *nranks_written);
/* Collective. Fills meta, *frame_times (malloc'ed, nframe entries), the local values and
 * *nranks_written (if not NULL: the rank count that wrote the file). */
int checkpoint_read(MPI_Comm comm, const char *path, const model *m, const decomp *d,
                    ckpt_meta *meta, real **frame_times, real *u, real *v, real *a, real *q,
                    int *nranks_written);
/* Rank 0, a restart from the checkpoint of run increment inc (history_resume): remove the
 * checkpoints in outdir of later increments (also .tmp), which belong to the abandoned run,
 * and continue the rotation from inc. 0, or PS_EINPUT. */
int checkpoint_prune(const char *outdir, long long inc);

#endif

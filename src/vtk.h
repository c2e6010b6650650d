/* vtk.h: VTK XML output — one .vtu piece per rank per frame, a .pvtu per frame (rank 0)
 * and OUT/run.pvd listing the frames (rank 0). Plain arrays in; no MPI inside. */
#ifndef PARASOL_VTK_H
#define PARASOL_VTK_H

#include "types.h"

typedef struct {
  lidx nnode;            /* local nodes written by this rank (element-mode nodes) */
  const gidx *node_id;   /* deck id per node (written as a point field "node_id") */
  const real *X;         /* 3*nnode reference coordinates */
  const real *u, *v;     /* 3*nnode displacement, velocity */
  lidx ncell;            /* local elements */
  const int *cell_type;  /* ELEM_* per cell */
  const lidx *cell_ptr;  /* ncell+1, CSR into cell_conn */
  const lidx *cell_conn; /* local node indices, deck node order per element */
  const gidx *cell_id;   /* deck element id per cell */
  int rank;              /* written as cell field "rank" */
  real time;             /* the frame's time: field TimeValue, written as in run.pvd */
  const real *stress;    /* 6*ncell Cauchy stress, global XX YY ZZ XY YZ XZ, element average; NULL: zeros */
  const real *strain;    /* 6*ncell Green-Lagrange strain, same layout; NULL: zeros */
  const real *wrinkle_frac; /* 3*ncell fractions of Gauss points taut, wrinkled, slack; NULL: zeros */
  const real *pstress;   /* 2*ncell: principal 2nd P-K stresses (major, minor), element average; NULL: zeros */
} vtk_piece;

/* Write OUT/frames/frame-FFFFFF-rRRRR.vtu (this rank's piece). Returns 0 or PS_EINPUT
 * with a message (unwritable directory, write failure, full disk). */
int vtk_write_piece(const char *outdir, int frame, const vtk_piece *p);
/* Rank 0 only: OUT/frames/frame-FFFFFF.pvtu naming nranks pieces. */
int vtk_write_pvtu(const char *outdir, int frame, int nranks);
/* Rank 0 only, a restart on nranks ranks from frame first on: remove the pieces
 * OUT/frames/frame-FFFFFF-rRRRR.vtu with FFFFFF >= first and RRRR >= nranks, which a run
 * on more ranks left past its checkpoint and no frame this run writes names. Returns 0 or
 * PS_EINPUT with a message (a piece that cannot be removed); no frames directory is 0. */
int vtk_prune_pieces(const char *outdir, int first, int nranks);
/* Rank 0 only: rewrite OUT/run.pvd with frames 0..nframes-1 at times[]. */
int vtk_write_pvd(const char *outdir, int nframes, const real *times);
/* The time a frame shows (TimeValue, run.pvd): t rounded to 12 significant digits, so the
 * round-off of summed increments goes (0.0010000000000000002 -> 0.001); the text written
 * for it is its shortest round-trip form (ps_real_text). */
real vtk_frame_time(real t);

#endif

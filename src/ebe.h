/* ebe.h: the element loops of one rank — element force and effective matrix
 * generation, element-by-element matrix-vector products, and the race-free gather of
 * element-corner results into nodes (LULESH's way: every element writes its own corner
 * slots, a node loop sums them in a fixed order; no atomics; same bits for any thread
 * count). Vectors here are element-mode: 3 values per local node (owned + ghost). */
#ifndef PARASOL_EBE_H
#define PARASOL_EBE_H

#include "decomp.h"
#include "eblock.h"
#include "vtk.h"

/* State snapshots (ebe_state_diff): the trace's, and the states of the last pass with matrices. */
enum { EBE_SNAP_TRACE = 0, EBE_SNAP_MATRICES = 1, EBE_NSNAP = 2 };

/* Distributed element loads (pressure, drag) of the current step, per block. */
typedef struct {
  int kind;               /* DLOAD_P or DLOAD_DRAG */
  int amp;                /* amplitude index or -1 */
  real value;             /* p or c */
  real vair[3];           /* drag: air velocity */
  int block;
  lidx n;
  lidx *elems;            /* elements of that block it applies to */
} ebe_load;

typedef struct {
  decomp *d;
  real *corner;           /* 3*nslot corner results */
  real *corner9;          /* per slot: 3x3 diagonal block (9) or diagonal (3) of K_e, see capture */
  int capture;            /* 0, or EBE_CAPTURE_DIAG / _BLOCKS: the element pass also stores them */
  int captured;           /* what corner9 holds for the element matrices now stored */
  int nload;
  ebe_load *loads;
  real **pe, **ce, **cv;  /* per block: pressure, drag coefficient, c*v_air per element (NULL: none) */
  real **fscale;          /* per block, per element: |R_e|^2 + |P_e|^2 of the last force pass */
  real **hg;              /* per M3D4 block with HOURGLASS damping: per element sqrt(h m_e) g
                           * (membrane_hourglass_mode; 0 for a degenerate reference), else NULL */
  real **geo;             /* per membrane block: each element's reference geometry (membrane_geom_elem),
                           * NULL where some element's reference is degenerate (then from X each time) */
  int nthreads;
  double *thread_cpu;     /* per-thread CPU seconds in the element phase */
  struct lbsr_s *scatter; /* ebe_set_scatter: the pass sums K_e into this instead of storing it */
  real **dmass;           /* ebe_set_mass: per membrane/cable block, per element, the scalar
                           * nn x nn consistent mass minus its row sums (NULL: lumped only) */
  unsigned char **snap[EBE_NSNAP];   /* per snapshot slot, per block: the states it last recorded */
  int rate;               /* ebe_set_rate: the passes add the sections' damping stress (BETA) */
  int consistent;         /* the passes with matrices add dmass (mass_ca + mass_cd d) */
  real mass_ca, mass_cd;
  real *load_corner;      /* ebe_load_for_elems: corner slots of the element loads (allocated on first use) */
  real *cell_out;         /* ebe_cells_for_elems: EBE_CELL_REALS per local element (allocated on first use) */
  int warm, warming;      /* SMPI build, PARASOL_SMPI_WARM=1: each element pass runs once untimed first */
} ebe_ctx;

enum { EBE_CAPTURE_DIAG = 1, EBE_CAPTURE_BLOCKS = 2 };
enum { EBE_CELL_REALS = 6 + 6 + 3 + 2 };   /* stress, strain, wrinkle fractions, principal S */

int ebe_create(decomp *d, ebe_ctx **e);
/* Ask the element pass to store, beside each K_e, its node diagonal (EBE_CAPTURE_DIAG) or
 * 3x3 node-diagonal blocks (EBE_CAPTURE_BLOCKS) while K_e is in cache; ebe_diag and
 * ebe_diag_blocks then gather those instead of reading every K_e again (0: off). */
void ebe_set_capture(ebe_ctx *e, int what);
/* With A (lbsr.h) the passes with matrices sum each K_e into A while it is in cache
 * (lbsr_add_elem) instead of storing it (elem_block.K then stays as it was: nothing may read
 * it — not ebe_apply, amg or the coarse space); NULL: store them. Only with one thread
 * (e->nthreads == 1; returns 0 and leaves it off otherwise). */
int ebe_set_scatter(ebe_ctx *e, struct lbsr_s *A);
void ebe_destroy(ebe_ctx **e);
/* Consistent mass (MASS=CONSISTENT, docs/THEORY.md): the driver keeps the lumped (row-sum)
 * masses on its diagonal, and the element side adds what the consistent matrix has beyond
 * them, dM_e = M_e - diag(row sums of M_e), whose rows sum to zero. consistent = 1: the passes
 * with matrices add dM_e (ca + cd d) to K_e (d the block's damping; ca = 1/(beta dt^2),
 * cd = (1+alpha) gamma/(beta dt)), and ebe_mass_apply gives the residual's part. 0: off.
 * Returns KERN_OK or the worst reason met computing dM_e (a degenerate element). */
int ebe_set_mass(ebe_ctx *e, int consistent, real ca, real cd);
/* y = sum_e dM_e (a_e + d b_e) (element mode in: z holds (a, b) as 6 values per local node;
 * element mode out, 3 per node, partial at ghosts), in the fixed slot order. */
void ebe_mass_apply(ebe_ctx *e, const real *z, real *y);

/* Replace the element loads by those of step s of model m (collective-free). */
void ebe_set_step_loads(ebe_ctx *e, const model *m, int s);
/* Evaluate the load magnitudes at step time t: value * amplitude(t) for loads with an
 * amplitude, value * ramp for loads without (ramp = 1 in dynamics, t/T in statics). */
void ebe_set_time(ebe_ctx *e, const model *m, real t, real ramp);

/* Element pass at displacement u and velocity v (element mode):
 *   F = wK * sum_e (R_e - Ppressure_e - Pdrag_e)        gathered into F (element mode)
 *   K_e = wK * (K_int + K_load + cv * Cd)               stored per element (if want_K)
 * Returns KERN_OK or the worst kernel reason met on this rank. */
int ebe_force_for_elems(ebe_ctx *e, const real *u, const real *v, real wK, real cv,
                        int want_K, real *F);
/* The element loads alone at displacement u and velocity v (element mode): P = sum_e
 * (Ppressure_e + Pdrag_e) at the magnitudes of the last ebe_set_time, gathered into P
 * (element mode, partial at ghosts). For the energy balance; no matrices. Returns KERN_OK or
 * the worst kernel reason. */
int ebe_load_for_elems(ebe_ctx *e, const real *u, const real *v, real *P);
/* Force scale of the last ebe_force_for_elems on this rank: sum over elements of
 * |R_e|^2 + |P_e|^2 (internal and element loads before they cancel), summed in element
 * order so it is the same for any thread count. Newton's reference force uses it. */
real ebe_force_scale2(const ebe_ctx *e);
/* y = sum_e K_e x_e (element mode in, element mode out, ghosts are partial sums). */
void ebe_apply(ebe_ctx *e, const real *x, real *y);
/* diag = sum_e diag(K_e) (element mode, partial at ghosts). */
void ebe_diag(ebe_ctx *e, real *diag);
/* blk = sum_e of K_e's 3x3 node-diagonal blocks, 9 values per local node (row-major),
 * partial at ghosts; gathered in the fixed slot order like ebe_diag. */
void ebe_diag_blocks(ebe_ctx *e, real *blk);
/* Lumped nodal mass m and damping mass dm (sum of d_e * m_e), one value per local node. */
void ebe_lumped_mass(ebe_ctx *e, real *m, real *dm);
/* Gravity forces of the elements in elset (global element indices listed in s), per
 * local node (element mode, partial at ghosts): f += m_a * g * dir. */
void ebe_gravity(ebe_ctx *e, const set *s, gidx nelem_global, real g, const real dir[3], real *f);
/* Frame output (docs/OUTPUT.md): per cell, in local element order over the blocks, the
 * Cauchy stress and Green-Lagrange strain (6 each, global frame, kernels/recover.h), the
 * fractions of Gauss points taut / wrinkled / slack (3) and the mean principal 2nd P-K
 * stresses (2) of the displacement u (element mode). Fills buffers the context owns (valid
 * until the next call or ebe_destroy) and points p->stress, strain, wrinkle_frac, pstress
 * at them. */
/* Trace: the Gauss points (membranes with wrinkling) and cables whose state (taut, wrinkled,
 * slack) changed since the last call, with how many are now wrinkled, slack, and slack
 * cables (counts[0..2]); the first call counts against an all-taut start. */
long ebe_state_changes(ebe_ctx *e, long counts[3]);
/* The Gauss points (membranes with wrinkling) and tension-only cables of this rank whose
 * state differs from snapshot slot's; update != 0 records the current states there.
 * counts (may be NULL): wrinkled, slack membrane points, slack cables now. */
long ebe_state_diff(ebe_ctx *e, int slot, int update, long counts[3]);
/* on = 1 (dynamic steps): the force passes add the damping stress of sections with BETA > 0
 * from the velocities they are given (docs/THEORY.md); 0: elastic forces only. Returns whether
 * any local block has BETA > 0. */
int ebe_set_rate(ebe_ctx *e, int on);
void ebe_cells_for_elems(ebe_ctx *e, const real *u, vtk_piece *p);

#endif

/* enclosure.h: the closed surfaces among the pressure-loaded membranes, found once on the
 * whole model (the same on every rank), and their oriented enclosed volumes summed over one
 * rank's elements: a closed surface that turns inside out is an absurd state (docs/THEORY.md
 * "Absurd states"). */
#ifndef PARASOL_ENCLOSURE_H
#define PARASOL_ENCLOSURE_H

#include "decomp.h"

typedef struct {
  int nsurf;              /* closed surfaces */
  int nstep;
  int *esurf;             /* per model element: its closed surface, or -1 */
  real *c;                /* 3 per surface: the mean of its reference nodes (the volumes' origin) */
  real *A0, *V0;          /* per surface: reference area, reference volume (pressure_volume_elem) */
  signed char *orient;    /* nstep x nsurf: +1 or -1, the sign that makes its volume positive
                           * in step s; 0: the step puts no pressure on it, no test */
  unsigned char *inflates;  /* nstep x nsurf: the step's pressure acts to grow its volume */
} enclosure;

/* The closed surfaces of m: the membranes that some step's *DLOAD P loads, in edge-connected
 * components (edges between corner nodes); a component is closed when each of its edges is
 * used by exactly two of its elements, in opposite directions. Orientation per step: the sign
 * of V0 where |V0| > eps A0^{3/2}, else the sign of the step's pressure on it (the sum of its
 * elements' *DLOAD P values). No MPI; deterministic. */
void enclosure_find(const model *m, real eps, enclosure *en);
/* VA[2k] += this rank's elements' share of surface k's volume, VA[2k + 1] += of its area, at
 * displacement u (element mode: 3 per local node, ghosts current). */
void enclosure_volumes_local(const enclosure *en, const decomp *d, const real *u, real *VA);
/* The first surface of step s (summed VA) that turned inside out (its oriented volume below
 * -eps A0^{3/2}) or, where the step's pressure inflates it, collapsed (its area below
 * eps_area A0), with the reason in why[nwhy]; -1 if none. */
int enclosure_inside_out(const enclosure *en, int s, real eps, real eps_area, const real *VA, char *why, size_t nwhy);
void enclosure_free(enclosure *en);

#endif

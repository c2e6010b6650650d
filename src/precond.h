/* precond.h: the element-by-element preconditioners of K_eff = sum_e K_e + Dg, built from
 * the stored element matrices without an assembled matrix (DESIGN §4):
 *   jacobi   the study's point Jacobi, M = diag(K_eff);
 *   bjacobi  nodal block Jacobi, M = the 3x3 node-diagonal blocks of K_eff.
 * Fixed (Dirichlet) dofs get identity rows and columns, as in the operator (operator.c), so M
 * is the block diagonal of the very matrix GMRES solves. Vectors are system mode. */
#ifndef PARASOL_PRECOND_H
#define PARASOL_PRECOND_H

#include "comm.h"
#include "ebe.h"

typedef struct {
  int kind;            /* PRECOND_JACOBI or PRECOND_BJACOBI */
  lidx n;              /* system dofs, 3 per owned node */
  real *inv;           /* jacobi: 1 inverse diagonal per dof, bjacobi: 9 per node (row-major);
                        * room for every local node, set at the owned ones (the ghosts' after
                        * ebe_precond_localize) */
  real *work;          /* element-mode scratch: 3 (jacobi) or 9 (bjacobi) per local node */
  lidx nwork;
  long long singular;  /* bjacobi: nodes whose block fell back to point Jacobi (all set-ups) */
} ebe_precond;

/* Build M^-1 from the element matrices now stored in e, the nodal diagonal Dg and the
 * fixed flags (n system dofs). Collective (one globalize). */
void ebe_precond_setup(ebe_precond *p, int kind, ebe_ctx *e, comm_trace *t, lidx n,
                       const real *Dg, const unsigned char *fixed);
/* The owners' inverses at the ghosts too (one localize), for ebe_precond_apply_n over the
 * element-mode dofs. Collective. */
void ebe_precond_localize(ebe_precond *p, comm_trace *t);
/* y = M^-1 x (local, no communication): the first n system dofs, or the first len dofs of
 * element-mode vectors after ebe_precond_localize */
void ebe_precond_apply(const ebe_precond *p, const real *x, real *y);
void ebe_precond_apply_n(const ebe_precond *p, lidx len, const real *x, real *y);
void ebe_precond_free(ebe_precond *p);

/* out = inverse of the 3x3 block A (row-major) with dg added to its diagonal, rows and
 * columns of fixed components replaced by the identity. A block that is singular to
 * working precision (|det| <= 1e-12 max|A_ij|^3, or not finite) falls back to point
 * Jacobi (1/A_cc, 1 where A_cc = 0); returns 1 then, 0 otherwise. */
int block3_inverse(const real *A, const real *dg, const unsigned char *fixed, real *out);

#endif

/* lbsr.h: the rank's element matrices summed into one local block-sparse matrix.
 *
 * Rows and columns are the rank's local nodes (element mode: owned, then ghosts); block
 * (n, m) is the 3x3 sum of K_e's (node n, node m) blocks over the rank's elements that hold
 * both. y = A x is then exactly what ebe_apply computes — ghost rows are the same partial
 * sums, so comm_globalize finishes either product — with the element contributions summed
 * once per assembly instead of once per product: for the M3D4 airbag 81 stored values per
 * node against 144 per element, read once per GMRES iteration (docs/SOLVER.md, "products").
 * Nothing global is assembled and no new communication is needed.
 *
 * Rows are assembled and multiplied independently (threads split the rows; every row sums
 * its element blocks in the fixed ascending slot order), so the bits are the same for any
 * thread count. They differ from ebe_apply's by round-off: the sums are associated
 * differently. */
#ifndef PARASOL_LBSR_H
#define PARASOL_LBSR_H

#include "decomp.h"

typedef struct lbsr_s {
  lidx nrow;        /* local nodes */
  lidx nblk;        /* stored 3x3 blocks */
  lidx *ptr;        /* nrow+1: row -> its blocks */
  lidx *col;        /* nblk: column node, ascending within a row */
  real *val;        /* LBSR_BS nblk + 1: blocks by column (lbsr_at), one padding value at the end */
  lidx *spos;       /* nslot+1: slot k's corner blocks are pos[spos[k] .. spos[k+1]) */
  int *sblock;      /* nslot: the element block of slot k */
  lidx *pos;        /* for slot k (node n, corner a of element e) and each corner c of e:
                       the block (n, conn_e[c]) */
} lbsr;

/* Block j's entry (r, c): 9 values by columns. The product loads each column as a 4-wide
 * vector whose fourth lane is the next column's (or block's, or the padding value's) first
 * entry and ignores that lane (lbsr.c). */
#define LBSR_BS 9
static inline size_t lbsr_at(lidx j, int r, int c) { return (size_t)LBSR_BS * (size_t)j + 3 * (size_t)c + (size_t)r; }

/* The pattern of decomposition d's element matrices (payload blocks have none). */
int lbsr_create(const decomp *d, lbsr **out);
void lbsr_destroy(lbsr **A);
/* A = sum_e K_e from the stored element matrices (elem_block.K, panel layout). */
void lbsr_assemble(lbsr *A, const decomp *d);
/* The same sums from the element pass itself, while each K_e is in cache: lbsr_zero, then
 * lbsr_add_elem for every element in block and element order with its row-major K (as the
 * kernels write it) times w. One thread only: that order is every row's slot order, so
 * the sums and bits are lbsr_assemble's (ebe_set_scatter). */
void lbsr_zero(lbsr *A);
void lbsr_add_elem(lbsr *A, const elem_block *b, lidx i, const real *Kt, real w);
/* y = A x (element mode, 3 values per local node). */
void lbsr_apply(const lbsr *A, const real *x, real *y);

#endif

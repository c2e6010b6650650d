/* decomp.c: extract one rank's part of the global model.
 *
 * Local nodes: owned nodes in ascending global order, then ghosts (touched by a local
 * element, owned elsewhere) in ascending global order. Blocks group the rank's elements
 * by (type, section), in type order, elements in deck order inside a block. The gather
 * list maps each local node to the element corners that touch it, ascending, so every
 * node sum has one fixed order whatever the thread count. */
#include "decomp.h"
#include "env.h"
#include "error.h"

#include <stdlib.h>
#include <string.h>

typedef struct { lidx node; int rank; } node_rank;

static int cmp_node_rank(const void *a, const void *b)
{
  const node_rank *x = a, *y = b;
  if (x->node != y->node) return (x->node > y->node) - (x->node < y->node);
  return (x->rank > y->rank) - (x->rank < y->rank);
}

static void block_fill_section(const model *m, elem_block *b)
{
  const section *s = &m->secs[b->sec];
  const material *mt = s->material >= 0 ? &m->mats[s->material] : NULL;
  b->rho = mt ? mt->rho : 0.0;
  b->damping = mt ? mt->damping : 0.0;
  if (kernel_is_membrane(b->type)) {
    b->ms = (membrane_sec){mt->E, mt->nu, s->value, mt->rho, mt->no_compression, mt->damping_beta, mt->damping_hourglass};
  } else if (b->type == ELEM_T3D2) {
    b->cs = (cable_sec){mt->E, s->value, mt->rho, mt->no_compression, mt->damping_beta};
  } else {
    b->point_mass = s->value;
  }
}

/* Local nodes: owned, then ghosts, each in ascending global order (d->g2l, gnode, X, nown,
 * nloc); also counts the rank's elements. */
static void local_nodes(decomp *d, const model *m, const int *part, const int *owner)
{
  const int me = d->rank;
  gidx *g2l = ps_malloc((size_t)m->nnode * sizeof *g2l);
  for (gidx n = 0; n < m->nnode; n++) g2l[n] = -1;
  lidx nown = 0;
  for (gidx n = 0; n < m->nnode; n++)
    if (owner[n] == me) g2l[n] = nown++;
  lidx nloc = nown;
  unsigned char *ghost = ps_calloc((size_t)m->nnode, 1);
  for (gidx e = 0; e < m->nelem; e++) {
    if (part[e] != me) continue;
    d->nelem++;
    for (gidx k = m->eptr[e]; k < m->eptr[e + 1]; k++)
      if (owner[m->eind[k]] != me) ghost[m->eind[k]] = 1;
  }
  for (gidx n = 0; n < m->nnode; n++)
    if (ghost[n]) g2l[n] = nloc++;
  free(ghost);
  d->nown = nown; d->nloc = nloc; d->g2l = g2l;
  d->gnode = ps_malloc((size_t)nloc * sizeof *d->gnode);
  d->X = ps_malloc((size_t)(3 * nloc) * sizeof *d->X);
  for (gidx n = 0; n < m->nnode; n++)
    if (g2l[n] >= 0) {
      d->gnode[g2l[n]] = n;
      memcpy(d->X + 3 * g2l[n], m->X + 3 * n, 3 * sizeof(real));
    }
}

/* The blocks' arrays for cnt[k] elements of each present (type, section) key k (bidx[k]: its
 * block), corner slots numbered block after block (d->nslot: all of them). */
static void alloc_blocks(decomp *d, const model *m, const lidx *cnt, const int *bidx)
{
  const int nsec = m->nsec;
  lidx slot = 0;
  for (int k = 0; k < ELEM_NTYPES * nsec; k++) {
    if (bidx[k] < 0) continue;
    elem_block *b = &d->blocks[bidx[k]];
    b->type = k / nsec; b->sec = k % nsec;
    b->nnode = kernel_nnode(b->type); b->ndof = 3 * b->nnode; b->ngp = kernel_ngauss(b->type);
    b->conn = ps_malloc((size_t)cnt[k] * b->nnode * sizeof *b->conn);
    b->gelem = ps_malloc((size_t)cnt[k] * sizeof *b->gelem);
    b->elem_id = ps_malloc((size_t)cnt[k] * sizeof *b->elem_id);
    b->X = ps_malloc((size_t)cnt[k] * b->ndof * sizeof *b->X);
    b->sigma0 = ps_calloc((size_t)cnt[k], sizeof *b->sigma0);
    b->slot0 = slot;
    slot += cnt[k] * b->nnode;
    block_fill_section(m, b);
  }
  d->nslot = slot;
}

/* The rank's elements into their blocks in deck order: global index, id, initial stress,
 * local connectivity and reference coordinates. */
static void fill_blocks(decomp *d, const model *m, const int *part, const int *bidx)
{
  const int me = d->rank, nsec = m->nsec;
  for (gidx e = 0; e < m->nelem; e++) {
    if (part[e] != me) continue;
    elem_block *b = &d->blocks[bidx[m->etype[e] * nsec + m->esec[e]]];
    lidx i = b->nelem++;
    b->gelem[i] = e;
    b->elem_id[i] = m->elem_id[e];
    b->sigma0[i] = m->sigma0 ? m->sigma0[e] : 0.0;
    for (int a = 0; a < b->nnode; a++) {
      gidx n = m->eind[m->eptr[e] + a];
      b->conn[(size_t)i * b->nnode + a] = (lidx)d->g2l[n];
      memcpy(b->X + (size_t)i * b->ndof + 3 * a, m->X + 3 * n, 3 * sizeof(real));
    }
  }
}

/* blocks: one per (type, section) present on this rank, in type then section order */
static void make_blocks(decomp *d, const model *m, const int *part)
{
  const int me = d->rank, nsec = m->nsec;
  lidx *cnt = ps_calloc((size_t)(ELEM_NTYPES * nsec + 1), sizeof *cnt);
  for (gidx e = 0; e < m->nelem; e++)
    if (part[e] == me) cnt[m->etype[e] * nsec + m->esec[e]]++;
  int *bidx = ps_malloc((size_t)(ELEM_NTYPES * nsec + 1) * sizeof *bidx);
  for (int k = 0; k < ELEM_NTYPES * nsec; k++) bidx[k] = cnt[k] ? d->nblock++ : -1;
  d->blocks = ps_calloc((size_t)d->nblock + 1, sizeof *d->blocks);
  alloc_blocks(d, m, cnt, bidx);
  fill_blocks(d, m, part, bidx);
  free(cnt); free(bidx);
}

/* gather list: node -> corner slots, ascending (CSR d->slot_ptr, d->slot) */
static void gather_list(decomp *d)
{
  const lidx nloc = d->nloc;
  d->slot_ptr = ps_calloc((size_t)nloc + 1, sizeof *d->slot_ptr);
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    for (lidx k = 0; k < b->nelem * b->nnode; k++) d->slot_ptr[b->conn[k] + 1]++;
  }
  for (lidx n = 0; n < nloc; n++) d->slot_ptr[n + 1] += d->slot_ptr[n];
  d->slot = ps_malloc((size_t)(d->nslot + 1) * sizeof *d->slot);
  lidx *fill = ps_malloc((size_t)(nloc + 1) * sizeof *fill);
  memcpy(fill, d->slot_ptr, (size_t)nloc * sizeof *fill);
  for (int bi = 0; bi < d->nblock; bi++) {   /* blocks and corners ascending: slots sorted */
    const elem_block *b = &d->blocks[bi];
    for (lidx k = 0; k < b->nelem * b->nnode; k++) d->slot[fill[b->conn[k]]++] = b->slot0 + k;
  }
  free(fill);
}

/* The holders of each local node: its owner and the ranks of the elements that touch it,
 * ascending and once each, this rank included (CSR *hptr_out[nloc+1] into *hold_out). Every
 * rank derives them from the same full model, so the holders of a node agree everywhere. */
static void local_holders(const decomp *d, const model *m, const int *part, const int *owner,
                          lidx **hptr_out, int **hold_out)
{
  const lidx nloc = d->nloc;
  size_t npair = 0, cap = 2 * (size_t)nloc + 1024;
  node_rank *pairs = ps_malloc(cap * sizeof *pairs);
  for (lidx l = 0; l < nloc; l++) pairs[npair++] = (node_rank){l, owner[d->gnode[l]]};
  for (gidx e = 0; e < m->nelem; e++)
    for (gidx k = m->eptr[e]; k < m->eptr[e + 1]; k++) {
      const gidx l = d->g2l[m->eind[k]];
      if (l < 0) continue;
      if (npair == cap) { cap *= 2; pairs = ps_realloc(pairs, cap * sizeof *pairs); }
      pairs[npair++] = (node_rank){(lidx)l, part[e]};
    }
  qsort(pairs, npair, sizeof *pairs, cmp_node_rank);
  lidx *hptr = ps_calloc((size_t)nloc + 1, sizeof *hptr);
  int *hold = ps_malloc((npair + 1) * sizeof *hold);
  size_t nh = 0;
  for (size_t k = 0; k < npair; k++) {
    if (k > 0 && pairs[k].node == pairs[k - 1].node && pairs[k].rank == pairs[k - 1].rank) continue;
    hold[nh++] = pairs[k].rank;
    hptr[pairs[k].node + 1]++;
  }
  for (lidx l = 0; l < nloc; l++) hptr[l + 1] += hptr[l];
  free(pairs);
  *hptr_out = hptr;
  *hold_out = hold;
}

/* the communication trace from the owners of the ghosts and the other holders of each owned
 * node, and the interface sum's lists from the holders of every local node (collective) */
static int make_trace(MPI_Comm comm, decomp *d, const model *m, const int *part, const int *owner)
{
  const lidx nown = d->nown, nloc = d->nloc;
  int *lowner = ps_malloc((size_t)(nloc + 1) * sizeof *lowner);
  for (lidx l = 0; l < nloc; l++) lowner[l] = owner[d->gnode[l]];
  lidx *hptr;
  int *hold;
  local_holders(d, m, part, owner, &hptr, &hold);
  /* the other holders of each owned node */
  lidx *optr = ps_calloc((size_t)nown + 1, sizeof *optr);
  int *oranks = ps_malloc(((size_t)hptr[nown] + 1) * sizeof *oranks);
  lidx no = 0;
  for (lidx l = 0; l < nown; l++) {
    for (lidx k = hptr[l]; k < hptr[l + 1]; k++)
      if (hold[k] != d->rank) oranks[no++] = hold[k];
    optr[l + 1] = no;
  }
  int rc = comm_trace_create(comm, nown, nloc, d->gnode, lowner + nown, optr, oranks, 9, &d->trace);
  if (rc == PS_OK) {
    const char *sd = env()->sum_direct;
    const int direct_max = sd && atoi(sd) >= 1 ? atoi(sd) : COMM_SUM_DIRECT_MAX;
    rc = comm_sum_create(d->trace, nloc, d->gnode, hptr, hold, lowner, direct_max);
  }
  free(lowner); free(optr); free(oranks); free(hptr); free(hold);
  return rc;
}

int decomp_create(MPI_Comm comm, const model *m, const int *part, const int *owner, decomp **out)
{
  decomp *d = ps_calloc(1, sizeof *d);
  MPI_Comm_rank(comm, &d->rank);
  MPI_Comm_size(comm, &d->nranks);
  d->nnode_global = m->nnode;
  local_nodes(d, m, part, owner);
  make_blocks(d, m, part);
  gather_list(d);
  int rc = make_trace(comm, d, m, part, owner);
  if (rc) { decomp_destroy(&d); return rc; }
  *out = d;
  return PS_OK;
}

void decomp_destroy(decomp **dp)
{
  decomp *d = *dp;
  if (!d) return;
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    free(b->conn); free(b->gelem); free(b->elem_id); free(b->X); free(b->sigma0);
    free(b->K); free(b->wstate); free(b->slack);
  }
  free(d->blocks); free(d->gnode); free(d->X); free(d->slot_ptr); free(d->slot); free(d->g2l);
  comm_trace_destroy(&d->trace);
  free(d);
  *dp = NULL;
}

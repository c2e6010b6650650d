/* refine.c: greedy cost rebalancing of a partition along the dual graph. */
#include "internal.h"
#include "../src/error.h"

#include <stdlib.h>

#define REFINE_MAX_PASSES 64
#define REFINE_TOL 5e-3      /* parts within 0.5 % of the mean are left alone: chasing the
                                last 0.5 % with cables shreds the cut */

typedef struct { int a, b; gidx e; } refine_hop;   /* element e of part a borders part b */

static int refine_hop_cmp(const void *x, const void *y)
{
  const refine_hop *h = x, *k = y;
  if (h->a != k->a) return h->a - k->a;
  if (h->b != k->b) return h->b - k->b;
  return (h->e > k->e) - (h->e < k->e);
}

/* Path moves: when the heaviest part p borders only parts that are nearly as heavy (17 and
 * 18 Q9 side by side at 128 parts), no single move helps. Find by breadth-first search over
 * the part graph the nearest part t that can take one more element of p's heaviest boundary
 * class, and shift one element of that class along each hop p -> ... -> t: the parts in
 * between keep their cost, p loses and t gains one element's cost. Repeats while it lowers
 * the heaviest part. Deterministic: hops and BFS go in (part, part, element) order. */
static void refine_paths(const model *m, const idx_t *xadj, const idx_t *adjncy, int nparts,
                         int *part, double *cost, gidx *count, const double *ce,
                         const int *cls, double hi)
{
  gidx ne = m->nelem;
  int *prev = ps_malloc((size_t)nparts * sizeof *prev), *queue = ps_malloc((size_t)nparts * sizeof *queue);
  gidx *via = ps_malloc((size_t)nparts * sizeof *via);
  size_t cap = 1024;
  refine_hop *hop = ps_malloc(cap * sizeof *hop);
  gidx *hptr = ps_malloc(((size_t)nparts + 1) * sizeof *hptr);
  for (int iter = 0; iter < 4 * nparts + 100; iter++) {
    int p = 0;
    for (int r = 1; r < nparts; r++) if (cost[r] > cost[p]) p = r;
    if (cost[p] <= hi || count[p] <= 1) break;
    int k = -1;   /* heaviest class on p's boundary */
    double ck = 0;
    for (gidx e = 0; e < ne; e++) {
      if (part[e] != p || ce[e] <= ck) continue;
      for (idx_t j = xadj[e]; j < xadj[e + 1]; j++)
        if (part[adjncy[j]] != p) { k = cls[e]; ck = ce[e]; break; }
    }
    if (k < 0) break;
    size_t nh = 0;
    for (gidx e = 0; e < ne; e++) {
      if (cls[e] != k) continue;
      for (idx_t j = xadj[e]; j < xadj[e + 1]; j++) {
        int b = part[adjncy[j]];
        if (b == part[e]) continue;
        if (nh == cap) hop = ps_realloc(hop, (cap *= 2) * sizeof *hop);
        hop[nh++] = (refine_hop){part[e], b, e};
      }
    }
    qsort(hop, nh, sizeof *hop, refine_hop_cmp);
    for (int r = 0; r <= nparts; r++) hptr[r] = 0;
    for (size_t i = 0; i < nh; i++) hptr[hop[i].a + 1]++;
    for (int r = 0; r < nparts; r++) hptr[r + 1] += hptr[r];
    for (int r = 0; r < nparts; r++) prev[r] = -2;
    int head = 0, tail = 0, t = -1, best = -1;
    prev[p] = -1;
    queue[tail++] = p;
    while (head < tail && t < 0) {
      int a = queue[head++];
      for (gidx i = hptr[a]; i < hptr[a + 1]; i++) {
        int b = hop[i].b;
        if (prev[b] != -2 || (i > hptr[a] && hop[i - 1].b == b)) continue;
        prev[b] = a; via[b] = hop[i].e;
        queue[tail++] = b;
        if (cost[b] + ck <= hi) { t = b; break; }
        if (best < 0 || cost[b] < cost[best]) best = b;
      }
    }
    if (t < 0) t = best;
    if (t < 0 || !(cost[t] + ck < cost[p])) break;
    for (int b = t; b != p; b = prev[b]) {   /* shift one element along each hop */
      int a = prev[b];
      part[via[b]] = b;
      count[a]--; count[b]++;
    }
    cost[p] -= ck; cost[t] += ck;
  }
  free(prev); free(queue); free(via); free(hop); free(hptr);
}

/* Each move takes a boundary element e of an overloaded part p (above the mean by more than
 * REFINE_TOL) to its lightest neighbouring part q when q stays under that bound, or at
 * least ends lighter than p: either way cost[q] + c_e < cost[p], so the sum of squared part
 * costs strictly falls and the passes end. Elements move one at a time in index order: deterministic. A part is never
 * emptied. */
void balance_refine(const model *m, const balance_weights *w, const idx_t *xadj,
                    const idx_t *adjncy, int nparts, int *part)
{
  gidx ne = m->nelem;
  double *cost = ps_calloc((size_t)nparts, sizeof *cost), *ce = ps_malloc((size_t)ne * sizeof *ce);
  gidx *count = ps_calloc((size_t)nparts, sizeof *count);
  double total = 0;
  for (gidx e = 0; e < ne; e++) {
    ce[e] = balance_elem_cost(m, w, e);
    cost[part[e]] += ce[e];
    count[part[e]]++;
    total += ce[e];
  }
  double hi = total / nparts * (1 + REFINE_TOL);
  int *cls = ps_malloc((size_t)ne * sizeof *cls);
  for (gidx e = 0; e < ne; e++) cls[e] = balance_elem_costclass(m, e);
  refine_paths(m, xadj, adjncy, nparts, part, cost, count, ce, cls, hi);
  free(cls);
  for (int pass = 0; pass < REFINE_MAX_PASSES; pass++) {
    gidx moved = 0;
    for (gidx e = 0; e < ne; e++) {
      int p = part[e];
      if (cost[p] <= hi || count[p] <= 1) continue;
      int q = -1;
      for (idx_t j = xadj[e]; j < xadj[e + 1]; j++) {
        int r = part[adjncy[j]];
        if (r != p && (q < 0 || cost[r] < cost[q] || (cost[r] == cost[q] && r < q))) q = r;
      }
      if (q < 0) continue;
      /* q may rise to the bound, or beyond it only while staying lighter than p becomes */
      if (!(cost[q] + ce[e] <= hi || cost[q] + ce[e] <= cost[p] - ce[e])) continue;
      part[e] = q;
      cost[p] -= ce[e]; cost[q] += ce[e];
      count[p]--; count[q]++;
      moved++;
    }
    if (!moved) break;
  }
  free(cost); free(ce); free(count);
}

/* refine.c: greedy cost rebalancing of a partition along the dual graph. */
#include "internal.h"
#include "../src/error.h"

#include <stdlib.h>

#define REFINE_MAX_PASSES 64
#define REFINE_TOL 5e-3      /* parts within 0.5 % of the mean are left alone: chasing the
                                last 0.5 % with cables shreds the cut */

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

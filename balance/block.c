/* block.c: the study's strategy — contiguous runs of equal element count in deck order. */
#include "internal.h"

/* Part p gets elements [p·n/P, (p+1)·n/P): counts differ by at most one and none is empty
 * for P <= n. Costs are ignored on purpose: this reproduces the study's imbalance. */
int balance_block(const model *m, int nparts, const balance_weights *w, int *part)
{
  (void)w;
  gidx n = m->nelem;
  for (int p = 0; p < nparts; p++) {
    gidx b = n * p / nparts, e = n * (p + 1) / nparts;
    for (gidx i = b; i < e; i++) part[i] = p;
  }
  return 0;
}

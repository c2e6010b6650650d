/* t103_weighted: `weighted` brings the predicted cost imbalance under 1.05 on the G12-like
 * deck at P = 2, 4, 8, 16 (block is >= 1.8 there), and the quality report conserves what it
 * sums: part costs add to the total element cost, part element counts to nelem, owned nodes
 * to nnode; bytes are 24 per ghost node received plus 24 per ghost copy sent. */
#include "lib/synth_util.h"
#include <math.h>

int main(void)
{
  model m;
  synth_g12(&m);
  balance_weights w;
  balance_weights_default(&w);
  double total = 0;
  for (gidx e = 0; e < m.nelem; e++) total += balance_elem_cost(&m, &w, e);
  int *part = malloc((size_t)m.nelem * sizeof *part);
  const char *names[] = {"weighted", "block", "metis", "multi", "rcb", "sfc"};
  for (int P = 2; P <= 128; P *= 2)
    for (int k = 0; k < 6; k++) {
      SYNTH_ASSERT(balance_partition(&m, names[k], P, &w, part) == 0, "%s", ps_errmsg());
      balance_quality q;
      SYNTH_ASSERT(balance_quality_compute(&m, part, P, &w, &q) == 0, "%s", ps_errmsg());
      if (k == 0 && P <= 16)
        SYNTH_ASSERT(q.cost_imbalance < 1.05, "weighted P=%d cost imbalance %.4f", P,
                     q.cost_imbalance);
      double sc = 0;
      long long se = 0, so = 0, sg = 0;
      for (int p = 0; p < P; p++) {
        sc += q.part_cost[p]; se += q.part_elems[p]; so += q.part_owned[p]; sg += q.part_ghost[p];
        SYNTH_ASSERT(q.part_neighbors[p] <= q.max_neighbors && q.part_neighbors[p] < P,
                     "%s P=%d neighbours of %d", names[k], P, p);
      }
      SYNTH_ASSERT(fabs(sc - total) <= 1e-9 * total, "%s P=%d: part costs %.17g != total %.17g",
                   names[k], P, sc, total);
      SYNTH_ASSERT(se == m.nelem && so == m.nnode, "%s P=%d: elems %lld owned %lld", names[k], P,
                   se, so);
      SYNTH_ASSERT(q.bytes_per_exchange <= 48 * sg && (sg == 0) == (q.bytes_per_exchange == 0),
                   "%s P=%d: bytes %lld for %lld ghosts", names[k], P, q.bytes_per_exchange, sg);
      SYNTH_ASSERT(q.cost_imbalance >= 1 && q.node_imbalance >= 1 && q.count_imbalance >= 1,
                   "imbalance below 1");
      balance_quality_destroy(&q);
    }
  free(part);
  model_destroy(&m);
  return 0;
}

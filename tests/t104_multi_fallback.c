/* t104_multi_fallback: `multi` never hands METIS a constraint carried by a handful of
 * elements: the G12's 9 payloads are folded (and the note says so); a model where no type
 * has enough elements per part falls back to weighted (and says so); the result is still a
 * valid partition that balances cost and owned nodes. */
#include "lib/synth_util.h"

int main(void)
{
  model m;
  synth_g12(&m);
  balance_weights w;
  balance_weights_default(&w);
  int *part = malloc((size_t)m.nelem * sizeof *part);
  for (int P = 2; P <= 16; P *= 2) {
    SYNTH_ASSERT(balance_partition(&m, "multi", P, &w, part) == 0, "%s", ps_errmsg());
    SYNTH_ASSERT(strstr(balance_note(), "MASS (9) too few"), "P=%d: note '%s'", P, balance_note());
    balance_quality q;
    SYNTH_ASSERT(balance_quality_compute(&m, part, P, &w, &q) == 0, "%s", ps_errmsg());
    SYNTH_ASSERT(q.cost_imbalance < 1.10 && q.node_imbalance < 1.10,
                 "multi P=%d: cost %.3f node %.3f", P, q.cost_imbalance, q.node_imbalance);
    balance_quality_destroy(&q);
  }
  SYNTH_ASSERT(balance_partition(&m, "weighted", 4, &w, part) == 0 && balance_note()[0] == '\0',
               "weighted left a note: '%s'", balance_note());
  free(part);
  model_destroy(&m);

  /* 40 membranes, 30 cables, 2 masses over 8 parts: no type has 8 per part */
  synth_canopy(&m, 8, 40, ELEM_M3D4, 30, 2, 0);
  part = malloc((size_t)m.nelem * sizeof *part);
  SYNTH_ASSERT(balance_partition(&m, "multi", 8, &w, part) == 0, "%s", ps_errmsg());
  SYNTH_ASSERT(strstr(balance_note(), "fell back to weighted"), "note '%s'", balance_note());
  int *ref = malloc((size_t)m.nelem * sizeof *ref);
  SYNTH_ASSERT(balance_partition(&m, "weighted", 8, &w, ref) == 0, "%s", ps_errmsg());
  for (gidx e = 0; e < m.nelem; e++)
    SYNTH_ASSERT(part[e] == ref[e], "fallback differs from weighted at element %lld", (long long)e);
  free(ref); free(part);
  model_destroy(&m);
  return 0;
}

/* t102_block_study: `block` reproduces the study's pathology on a G12-like deck (2182 M3D9,
 * 3037 T3D2, 9 MASS in that order): at 2 ranks rank 0 gets all membranes plus 432 cables,
 * rank 1 the other 2605 cables and the 9 payloads, and the predicted cost imbalance is
 * >= 1.8. Counts per part differ by at most one for every P. */
#include "lib/synth_util.h"

int main(void)
{
  model m;
  synth_g12(&m);
  balance_weights w;
  balance_weights_default(&w);
  int *part = malloc((size_t)m.nelem * sizeof *part);
  SYNTH_ASSERT(balance_partition(&m, "block", 2, &w, part) == 0, "%s", ps_errmsg());
  long long c[2][ELEM_NTYPES] = {{0}};
  for (gidx e = 0; e < m.nelem; e++) c[part[e]][m.etype[e]]++;
  SYNTH_ASSERT(c[0][ELEM_M3D9] == 2182 && c[1][ELEM_M3D9] == 0, "membranes not all on rank 0");
  SYNTH_ASSERT(c[0][ELEM_T3D2] == 432 && c[1][ELEM_T3D2] == 2605 && c[1][ELEM_MASS] == 9,
               "rank 0: %lld cables, rank 1: %lld cables %lld masses (study: 432, 2605, 9)",
               c[0][ELEM_T3D2], c[1][ELEM_T3D2], c[1][ELEM_MASS]);
  balance_quality q;
  SYNTH_ASSERT(balance_quality_compute(&m, part, 2, &w, &q) == 0, "%s", ps_errmsg());
  SYNTH_ASSERT(q.cost_imbalance >= 1.8, "block P=2 cost imbalance %.3f < 1.8", q.cost_imbalance);
  SYNTH_ASSERT(q.count_imbalance < 1.001, "block P=2 count imbalance %.4f", q.count_imbalance);
  SYNTH_ASSERT(q.max_rank == 0 && q.max_counts[ELEM_M3D9] == 2182, "most loaded rank %d with %lld M3D9",
               q.max_rank, q.max_counts[ELEM_M3D9]);
  balance_quality_destroy(&q);
  for (int P = 3; P <= 128; P += 5) {
    SYNTH_ASSERT(balance_partition(&m, "block", P, &w, part) == 0, "%s", ps_errmsg());
    gidx *cnt = calloc((size_t)P, sizeof *cnt);
    for (gidx e = 0; e < m.nelem; e++) {
      cnt[part[e]]++;
      SYNTH_ASSERT(e == 0 || part[e] >= part[e - 1], "block P=%d not contiguous", P);
    }
    for (int p = 0; p < P; p++)
      SYNTH_ASSERT(cnt[p] == m.nelem / P || cnt[p] == m.nelem / P + 1, "block P=%d part %d has %lld",
                   P, p, (long long)cnt[p]);
    free(cnt);
  }
  free(part);
  model_destroy(&m);
  return 0;
}

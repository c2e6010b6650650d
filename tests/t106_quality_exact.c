/* t106_quality_exact: quality figures on a model small enough to count by hand.
 *   nodes      6 7 8        four M3D4 on a 3×3 node grid, columns split:
 *              3 4 5          e0 = (0 1 4 3), e2 = (3 4 7 6) on rank 0
 *              0 1 2          e1 = (1 2 5 4), e3 = (4 5 8 7) on rank 1
 * Dual graph (share >= 1 node): all four share node 4, so K4 with 6 edges, 4 cut.
 * Owners: column 0 -> rank 0, column 2 -> rank 1; shared 1, 4, 7 in order: 1 -> rank 0
 * (tie, lowest), 4 -> rank 1 (fewer), 7 -> rank 0 (tie). Owned 5 and 4 (imbalance 10/9);
 * ghosts: rank 0 one (4), rank 1 two (1, 7); bytes: rank 0 receives 24, sends 48 = 72, and
 * rank 1 the same; one neighbour each. */
#include "lib/synth_util.h"
#include <math.h>

int main(void)
{
  model m;
  model_init(&m);
  m.nnode = 9;
  m.X = calloc(27, sizeof *m.X);
  for (int n = 0; n < 9; n++) { m.X[3 * n] = n % 3; m.X[3 * n + 1] = n / 3; }
  m.nelem = 4;
  static const gidx conn[16] = {0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7};
  m.eptr = malloc(5 * sizeof *m.eptr);
  m.eind = malloc(16 * sizeof *m.eind);
  m.etype = malloc(4 * sizeof *m.etype);
  m.esec = malloc(4 * sizeof *m.esec);
  for (int e = 0; e <= 4; e++) m.eptr[e] = 4 * e;
  for (int k = 0; k < 16; k++) m.eind[k] = conn[k];
  for (int e = 0; e < 4; e++) { m.etype[e] = ELEM_M3D4; m.esec[e] = -1; }
  int part[4] = {0, 1, 0, 1}, own[9];
  balance_node_owners(&m, part, 2, own);
  static const int want[9] = {0, 0, 1, 0, 1, 1, 0, 0, 1};
  for (int n = 0; n < 9; n++) SYNTH_ASSERT(own[n] == want[n], "node %d owner %d, want %d", n, own[n], want[n]);
  balance_weights w;
  balance_weights_default(&w);
  balance_quality q;
  SYNTH_ASSERT(balance_quality_compute(&m, part, 2, &w, &q) == 0, "%s", ps_errmsg());
  SYNTH_ASSERT(q.edge_cut == 4, "edge cut %lld, want 4", q.edge_cut);
  SYNTH_ASSERT(fabs(q.weighted_edge_cut - 4 * w.cost[ELEM_M3D4]) < 1e-9, "weighted cut %g", q.weighted_edge_cut);
  SYNTH_ASSERT(q.part_owned[0] == 5 && q.part_owned[1] == 4, "owned %lld %lld", q.part_owned[0], q.part_owned[1]);
  SYNTH_ASSERT(q.part_ghost[0] == 1 && q.part_ghost[1] == 2, "ghosts %lld %lld", q.part_ghost[0], q.part_ghost[1]);
  SYNTH_ASSERT(q.bytes_per_exchange == 72, "bytes %lld, want 72", q.bytes_per_exchange);
  SYNTH_ASSERT(q.max_neighbors == 1 && q.part_neighbors[0] == 1 && q.part_neighbors[1] == 1, "neighbours");
  SYNTH_ASSERT(fabs(q.node_imbalance - 10.0 / 9.0) < 1e-12, "node imbalance %g", q.node_imbalance);
  SYNTH_ASSERT(q.cost_imbalance == 1.0 && q.count_imbalance == 1.0, "imbalances");
  SYNTH_ASSERT(q.max_counts[ELEM_M3D4] == 2, "max counts");
  balance_quality_destroy(&q);
  /* a wrinkling membrane costs more than a taut one */
  m.nmat = 1; m.mats = calloc(1, sizeof *m.mats); m.mats[0].no_compression = 1;
  m.nsec = 1; m.secs = calloc(1, sizeof *m.secs); m.secs[0] = (section){SEC_MEMBRANE, -1, 0, 1e-3, 0};
  m.esec[0] = 0;
  SYNTH_ASSERT(balance_elem_cost(&m, &w, 0) > balance_elem_cost(&m, &w, 1), "wrinkling not dearer");
  SYNTH_ASSERT(balance_elem_cost(&m, &w, 0) == w.cost_wrinkle[ELEM_M3D4], "wrinkle cost");
  model_destroy(&m);
  return 0;
}

/* t113_whole: the `whole` strategy (element cost and owned nodes balanced together) on the
 * G12-like synthetic deck (synth_g12), on `gen g12` itself and on uniform membranes, at
 * P = 2, 4, 8, 16, 32 (and 64, 128 on gen g12):
 *   - a valid partition: every element on exactly one part in range, no part empty, the same
 *     answer twice;
 *   - every node owned by exactly one rank, a rank that holds an element touching the node;
 *   - owned-node imbalance <= weighted's on the same deck and P (and <= 1.02 on gen g12 at
 *     P <= 32, where weighted's reaches 1.36 at 16), while the predicted cost imbalance
 *     stays within 0.01 (gen g12), 0.015 (synth_g12) and 0.02 (uniform Q4, where whole trades
 *     1.6 % of cost for half of weighted's node excess) of the best any partition can do.
 * The node imbalance is the one the run sees: balance_quality_compute's, from the owners of
 * balance_node_owners. */
#include "lib/synth_util.h"

static void check_owned_by_toucher(const model *m, const int *part, int P, const char *what)
{
  int *owner = malloc((size_t)m->nnode * sizeof *owner);
  balance_node_owners(m, part, P, owner);
  /* touched[n * P + r]: rank r holds an element touching n */
  unsigned char *touched = calloc((size_t)m->nnode * (size_t)P, 1);
  for (gidx e = 0; e < m->nelem; e++)
    for (gidx k = m->eptr[e]; k < m->eptr[e + 1]; k++)
      touched[(size_t)m->eind[k] * (size_t)P + (size_t)part[e]] = 1;
  for (gidx n = 0; n < m->nnode; n++) {
    SYNTH_ASSERT(owner[n] >= 0 && owner[n] < P, "%s P=%d: node %lld owner %d", what, P,
                 (long long)n, owner[n]);
    SYNTH_ASSERT(touched[(size_t)n * (size_t)P + (size_t)owner[n]],
                 "%s P=%d: node %lld owned by rank %d, which holds no element touching it",
                 what, P, (long long)n, owner[n]);
  }
  free(touched); free(owner);
}

static void check_deck(const model *m, const char *what, int pmax, double node_cap,
                       double cost_slack)
{
  balance_weights w;
  balance_weights_default(&w);
  int *part = malloc((size_t)m->nelem * sizeof *part), *again = malloc((size_t)m->nelem * sizeof *again);
  int *wpart = malloc((size_t)m->nelem * sizeof *wpart);
  gidx *cnt = malloc((size_t)pmax * sizeof *cnt);
  for (int P = 2; P <= pmax; P *= 2) {
    SYNTH_ASSERT(balance_partition(m, "whole", P, &w, part) == 0, "%s P=%d: %s", what, P, ps_errmsg());
    SYNTH_ASSERT(balance_partition(m, "whole", P, &w, again) == 0, "%s", ps_errmsg());
    SYNTH_ASSERT(memcmp(part, again, (size_t)m->nelem * sizeof *part) == 0,
                 "%s P=%d: whole is not deterministic", what, P);
    memset(cnt, 0, (size_t)P * sizeof *cnt);
    for (gidx e = 0; e < m->nelem; e++) {
      SYNTH_ASSERT(part[e] >= 0 && part[e] < P, "%s P=%d: element %lld on part %d", what, P,
                   (long long)e, part[e]);
      cnt[part[e]]++;
    }
    for (int r = 0; r < P; r++) SYNTH_ASSERT(cnt[r] > 0, "%s P=%d: part %d empty", what, P, r);
    check_owned_by_toucher(m, part, P, what);

    SYNTH_ASSERT(balance_partition(m, "weighted", P, &w, wpart) == 0, "%s", ps_errmsg());
    balance_quality q, qw;
    SYNTH_ASSERT(balance_quality_compute(m, part, P, &w, &q) == 0, "%s", ps_errmsg());
    SYNTH_ASSERT(balance_quality_compute(m, wpart, P, &w, &qw) == 0, "%s", ps_errmsg());
    double bound = balance_cost_bound(m, &w, P);
    if (getenv("T113_VERBOSE"))
      printf("%s P=%d whole cost %.4f nodes %.4f cut %lld | weighted cost %.4f nodes %.4f cut %lld | bound %.4f\n",
             what, P, q.cost_imbalance, q.node_imbalance, q.edge_cut, qw.cost_imbalance,
             qw.node_imbalance, qw.edge_cut, bound);
    SYNTH_ASSERT(q.node_imbalance <= qw.node_imbalance + 1e-12,
                 "%s P=%d: whole's owned-node imbalance %.4f above weighted's %.4f", what, P,
                 q.node_imbalance, qw.node_imbalance);
    if (node_cap > 0 && P <= 32)
      SYNTH_ASSERT(q.node_imbalance <= node_cap, "%s P=%d: whole's owned-node imbalance %.4f > %.2f",
                   what, P, q.node_imbalance, node_cap);
    SYNTH_ASSERT(q.cost_imbalance <= bound + cost_slack,
                 "%s P=%d: whole's cost imbalance %.4f, bound %.4f + %.3f", what, P,
                 q.cost_imbalance, bound, cost_slack);
    balance_quality_destroy(&q);
    balance_quality_destroy(&qw);
  }
  free(part); free(again); free(wpart); free(cnt);
}

int main(void)
{
  model m;
  synth_g12(&m);
  check_deck(&m, "synth_g12", 32, 0, 0.015);
  model_destroy(&m);
  synth_canopy(&m, 32, 1024, ELEM_M3D4, 0, 0, 0);   /* uniform membranes: cost ~ nodes */
  check_deck(&m, "q4 canopy", 32, 0, 0.02);
  model_destroy(&m);

  synth_scene_deck("g12", "/tmp/t113_g12.inp", &m);
  check_deck(&m, "g12", 128, 1.02, 0.01);
  model_destroy(&m);
  return 0;
}

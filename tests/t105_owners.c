/* t105_owners: balance_node_owners gives every node exactly one owner among the ranks that
 * touch it, is deterministic, balances owned nodes (uniform membranes: within 0.04 + two nodes of the element imbalance; multi on the
 * G12-like deck: < 1.10), and sends untouched nodes to the least loaded ranks. */
#include "lib/synth_util.h"

static void check_owners(const model *m, const int *part, int P, const int *owner, gidx touched_nodes)
{
  gidx *nptr = calloc((size_t)m->nnode + 1, sizeof *nptr);
  for (gidx n = 0; n < m->nnode; n++) {
    SYNTH_ASSERT(owner[n] >= 0 && owner[n] < P, "node %lld owner %d", (long long)n, owner[n]);
    if (n >= touched_nodes) continue;
    int ok = 0;
    for (gidx e = 0; e < m->nelem && !ok; e++)
      if (part[e] == owner[n])
        for (gidx k = m->eptr[e]; k < m->eptr[e + 1]; k++) ok |= m->eind[k] == n;
    SYNTH_ASSERT(ok, "node %lld owned by rank %d, which does not touch it", (long long)n, owner[n]);
  }
  free(nptr);
}

int main(void)
{
  balance_weights w;
  balance_weights_default(&w);
  model m;
  synth_canopy(&m, 32, 1024, ELEM_M3D4, 0, 0, 0);    /* uniform membranes */
  int *part = malloc((size_t)m.nelem * sizeof *part);
  int *own = malloc((size_t)m.nnode * sizeof *own), *own2 = malloc((size_t)m.nnode * sizeof *own2);
  for (int P = 2; P <= 32; P *= 2) {
    SYNTH_ASSERT(balance_partition(&m, "metis", P, &w, part) == 0, "%s", ps_errmsg());
    balance_node_owners(&m, part, P, own);
    balance_node_owners(&m, part, P, own2);
    SYNTH_ASSERT(memcmp(own, own2, (size_t)m.nnode * sizeof *own) == 0, "not deterministic");
    check_owners(&m, part, P, own, m.nnode);
    balance_quality q;
    SYNTH_ASSERT(balance_quality_compute(&m, part, P, &w, &q) == 0, "%s", ps_errmsg());
    /* owners cannot balance better than METIS balanced the elements they come from */
    SYNTH_ASSERT(q.node_imbalance < q.count_imbalance + 0.04 + 2.0 * P / (double)m.nnode,
                 "uniform membranes P=%d: owned-node imbalance %.3f (elements %.3f)", P,
                 q.node_imbalance, q.count_imbalance);
    if (getenv("T105_VERBOSE")) printf("P=%d nodes %.3f elems %.3f\n", P, q.node_imbalance, q.count_imbalance);
    balance_quality_destroy(&q);
  }
  free(part); free(own); free(own2);
  model_destroy(&m);

  synth_g12(&m);
  /* three free nodes at the end that no element touches */
  gidx nt = m.nnode;
  m.X = realloc(m.X, (size_t)(nt + 3) * 3 * sizeof *m.X);
  m.node_id = realloc(m.node_id, (size_t)(nt + 3) * sizeof *m.node_id);
  for (int i = 0; i < 3; i++) { m.X[3 * (nt + i)] = m.X[3 * (nt + i) + 1] = m.X[3 * (nt + i) + 2] = 0; m.node_id[nt + i] = nt + i + 1; }
  m.nnode = nt + 3;
  part = malloc((size_t)m.nelem * sizeof *part);
  own = malloc((size_t)m.nnode * sizeof *own);
  for (int P = 2; P <= 16; P *= 2) {
    SYNTH_ASSERT(balance_partition(&m, "multi", P, &w, part) == 0, "%s", ps_errmsg());
    balance_node_owners(&m, part, P, own);
    check_owners(&m, part, P, own, nt);
    gidx *cnt = calloc((size_t)P, sizeof *cnt);
    for (gidx n = 0; n < nt; n++) cnt[own[n]]++;
    for (int i = 0; i < 3; i++) {   /* each free node goes to a least loaded rank of its time */
      int r = own[nt + i];
      for (int p = 0; p < P; p++)
        SYNTH_ASSERT(cnt[r] < cnt[p] || (cnt[r] == cnt[p] && r <= p),
                     "P=%d: free node %d to rank %d (%lld owned) while rank %d owns %lld", P, i, r,
                     (long long)cnt[r], p, (long long)cnt[p]);
      cnt[r]++;
    }
    double mx = 0;
    for (int p = 0; p < P; p++) if (cnt[p] > mx) mx = (double)cnt[p];
    SYNTH_ASSERT(mx * P / (double)m.nnode < 1.10, "multi P=%d: owned-node imbalance %.3f", P,
                 mx * P / (double)m.nnode);
    free(cnt);
  }
  free(part); free(own);
  model_destroy(&m);
  return 0;
}

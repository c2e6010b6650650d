/* t110_coarse_grains: `weighted` and `calibrated` reach a predicted cost imbalance <= 1.04 at
 * every P = 2..128 when the elements are coarse grains: decks whose heavy membranes divide
 * evenly over 128 parts (every part must then hold exactly its share of them, give or take
 * the ones the cable-carrying parts trade for cables), under the built-in costs, issue 5's
 * calibrated costs (M3D9 8139 ns, T3D2 36 ns: weighted had 1.052 at 128 parts, four parts
 * with 18 Q9 beside parts of 16 Q9 + 230 cables) and a coarser table; also on the G12 scene
 * itself (`parasol gen g12`). Decks: 17 x 128 Q9 (the G12 counts, 64 lines of 8 cables),
 * 3 x 128 Q9, 5 x 128 Q4 (a refinement that moves only whole grains fails them: 1.058, -, 1.197
 * at 128 parts; G12 1.052). The answer is the same twice, and the edge cut stays within 2.5
 * times unit-weight METIS's: `weighted` refines the partitions of three METIS tolerances and
 * keeps the best (worst 2.02, geometric mean over the table 0.99),
 * where one tight tolerance reached 2.92 (5 Q4 per part at 8 parts) and 2.12 (q9x17 at 32).
 * T110_VERBOSE=1 prints the table. */
#include "lib/synth_util.h"

static int verbose;

static void check_deck(const model *m, const char *deck, const balance_weights *w)
{
  balance_weights wc = *w;   /* 'calibrated' takes weights only from a file; pretend */
  if (strcmp(wc.source, "built-in defaults") == 0) snprintf(wc.source, sizeof wc.source, "t110");
  int *a = malloc((size_t)m->nelem * sizeof *a), *b = malloc((size_t)m->nelem * sizeof *b);
  const char *names[] = {"weighted", "calibrated"};
  for (int P = 2; P <= 128; P *= 2) {
    SYNTH_ASSERT(balance_partition(m, "metis", P, &wc, a) == 0, "%s", ps_errmsg());
    balance_quality q0;
    SYNTH_ASSERT(balance_quality_compute(m, a, P, &wc, &q0) == 0, "%s", ps_errmsg());
    double bound = balance_cost_bound(m, &wc, P);
    for (int k = 0; k < 2; k++) {
      SYNTH_ASSERT(balance_partition(m, names[k], P, &wc, a) == 0, "%s", ps_errmsg());
      SYNTH_ASSERT(balance_partition(m, names[k], P, &wc, b) == 0, "%s", ps_errmsg());
      for (gidx e = 0; e < m->nelem; e++)
        SYNTH_ASSERT(a[e] == b[e], "%s %s (%s) P=%d: element %lld on part %d, then %d", deck,
                     names[k], w->source, P, (long long)e, a[e], b[e]);
      balance_quality q;
      SYNTH_ASSERT(balance_quality_compute(m, a, P, &wc, &q) == 0, "%s", ps_errmsg());
      if (verbose)
        printf("%-8s %-10s %-22.22s P=%3d cost %.4f bound %.4f cut %6lld (metis %6lld) M3D9 %lld\n",
               deck, names[k], w->source, P, q.cost_imbalance, bound, q.edge_cut, q0.edge_cut,
               q.max_counts[ELEM_M3D9]);
      SYNTH_ASSERT(q.cost_imbalance <= 1.04, "%s %s (%s) P=%d: cost imbalance %.4f > 1.04 "
                   "(bound %.4f; heaviest part %d: %lld M3D9 %lld M3D4 %lld T3D2)", deck, names[k],
                   w->source, P, q.cost_imbalance, bound, q.max_rank, q.max_counts[ELEM_M3D9],
                   q.max_counts[ELEM_M3D4], q.max_counts[ELEM_T3D2]);
      SYNTH_ASSERT(q.edge_cut <= 2.5 * q0.edge_cut + 64, "%s %s (%s) P=%d: edge cut %lld, "
                   "metis %lld", deck, names[k], w->source, P, q.edge_cut, q0.edge_cut);
      balance_quality_destroy(&q);
    }
    balance_quality_destroy(&q0);
  }
  free(a); free(b);
}

int main(void)
{
  verbose = getenv("T110_VERBOSE") != NULL;
  balance_weights wd, wcal, wcoarse;
  balance_weights_default(&wd);
  wcal = wd;   /* experiments/balance/results/weights.txt of issue 5 */
  wcal.cost[ELEM_M3D3] = 343.094; wcal.cost[ELEM_M3D4] = 1413.69; wcal.cost[ELEM_M3D9] = 8138.78;
  wcal.cost[ELEM_T3D2] = 36.0168; wcal.cost[ELEM_MASS] = 12.0684;
  wcal.cost_wrinkle[0] = 401.566; wcal.cost_wrinkle[1] = 1515.29; wcal.cost_wrinkle[2] = 8312.71;
  snprintf(wcal.source, sizeof wcal.source, "issue-5 calibrated");
  wcoarse = wcal;   /* a membrane 1000 cables */
  wcoarse.cost[ELEM_M3D4] = wcoarse.cost_wrinkle[1] = 36016.8;
  wcoarse.cost[ELEM_M3D9] = wcoarse.cost_wrinkle[2] = 36016.8;
  snprintf(wcoarse.source, sizeof wcoarse.source, "membrane = 1000 cables");
  const balance_weights *ws[] = {&wd, &wcal, &wcoarse};

  model m;
  /* 2176 = 17 x 128 Q9 (wrinkling, as `gen g12`), 64 lines of 8 cables: every part must
   * hold exactly 17 Q9 at 128 parts */
  synth_canopy(&m, 64, 2176, ELEM_M3D9, 512, 9, 1);
  for (int i = 0; i < 3; i++) check_deck(&m, "q9x17", ws[i]);
  model_destroy(&m);
  /* 3 x 128 Q9: grains of a third of a part at 128 */
  synth_canopy(&m, 16, 384, ELEM_M3D9, 64, 1, 1);
  for (int i = 0; i < 3; i++) check_deck(&m, "q9x3", ws[i]);
  model_destroy(&m);
  /* 5 x 128 Q4 (a fifth of a part at 128), 32 lines of 2 cables */
  synth_canopy(&m, 32, 640, ELEM_M3D4, 64, 3, 0);
  for (int i = 0; i < 3; i++) check_deck(&m, "q4x5", ws[i]);
  model_destroy(&m);

  synth_scene_deck("g12", "/tmp/t110_g12.inp", &m);
  for (int i = 0; i < 2; i++) check_deck(&m, "g12", ws[i]);
  model_destroy(&m);
  return 0;
}

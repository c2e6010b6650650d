/* t101_strategies: every strategy in the table gives a valid part for every element, no
 * empty part, the same answer twice, handles nparts = 1 and nparts = nelem, and refuses
 * nparts > nelem and unknown names with a message that says what is wrong. */
#include "lib/synth_util.h"

static void check_one(const model *m, const char *name, int P, const balance_weights *w,
                      int *a, int *b)
{
  int s = balance_partition(m, name, P, w, a);
  SYNTH_ASSERT(s == 0, "%s P=%d: failed: %s", name, P, ps_errmsg());
  s = balance_partition(m, name, P, w, b);
  SYNTH_ASSERT(s == 0, "%s P=%d: second call failed: %s", name, P, ps_errmsg());
  gidx *cnt = calloc((size_t)P, sizeof *cnt);
  for (gidx e = 0; e < m->nelem; e++) {
    SYNTH_ASSERT(a[e] >= 0 && a[e] < P, "%s P=%d: element %lld on part %d", name, P,
                 (long long)e, a[e]);
    SYNTH_ASSERT(a[e] == b[e], "%s P=%d: element %lld differs between two calls", name, P,
                 (long long)e);
    cnt[a[e]]++;
  }
  for (int p = 0; p < P; p++)
    SYNTH_ASSERT(cnt[p] > 0, "%s P=%d: part %d empty", name, P, p);
  free(cnt);
}

int main(void)
{
  balance_weights w;
  balance_weights_default(&w);
  /* 'calibrated' wants weights that came from a file; pretend these did */
  balance_weights wc = w;
  snprintf(wc.source, sizeof wc.source, "t101 (test weights)");
  const char *const *names = balance_strategy_names();
  int nnames = 0;
  while (names[nnames]) nnames++;
  SYNTH_ASSERT(nnames >= 6, "only %d strategies", nnames);
  const char *must[] = {"block", "metis", "weighted", "multi", "calibrated"};
  for (int i = 0; i < 5; i++) {
    int found = 0;
    for (int k = 0; k < nnames; k++) found |= strcmp(names[k], must[i]) == 0;
    SYNTH_ASSERT(found, "strategy %s missing from the table", must[i]);
  }

  model m;
  synth_g12(&m);
  int *a = malloc((size_t)m.nelem * sizeof *a), *b = malloc((size_t)m.nelem * sizeof *b);
  const int Ps[] = {1, 2, 3, 4, 7, 8, 16, 64, 128};
  for (int k = 0; k < nnames; k++)
    for (size_t i = 0; i < sizeof Ps / sizeof Ps[0]; i++) {
      check_one(&m, names[k], Ps[i], &wc, a, b);
      if (Ps[i] == 1)
        for (gidx e = 0; e < m.nelem; e++)
          SYNTH_ASSERT(a[e] == 0, "%s P=1: element %lld on part %d", names[k], (long long)e, a[e]);
    }
  free(a); free(b);
  model_destroy(&m);

  /* a small mixed model: nparts up to nelem, then beyond */
  synth_canopy(&m, 4, 6, ELEM_M3D4, 5, 1, 0);   /* 12 elements */
  a = malloc((size_t)m.nelem * sizeof *a); b = malloc((size_t)m.nelem * sizeof *b);
  for (int k = 0; k < nnames; k++)
    for (int P = 1; P <= (int)m.nelem; P++) check_one(&m, names[k], P, &wc, a, b);
  for (int k = 0; k < nnames; k++) {
    int s = balance_partition(&m, names[k], 16, &wc, a);
    SYNTH_ASSERT(s == PS_EINPUT, "%s: 16 parts of 12 elements gave %d", names[k], s);
    SYNTH_ASSERT(strstr(ps_errmsg(), "cannot split 12 elements over 16 ranks"),
                 "%s: message '%s'", names[k], ps_errmsg());
  }
  SYNTH_ASSERT(balance_partition(&m, "nonsense", 2, &w, a) == PS_EINPUT &&
               strstr(ps_errmsg(), "unknown balance strategy 'nonsense'") &&
               strstr(ps_errmsg(), "weighted"), "unknown strategy: '%s'", ps_errmsg());
  SYNTH_ASSERT(balance_partition(&m, "metis", 0, &w, a) == PS_EINPUT, "0 parts accepted");
  /* calibrated without any weights file must say how to get one */
  setenv("XDG_CACHE_HOME", "/nonexistent/t101", 1);
  SYNTH_ASSERT(balance_partition(&m, "calibrated", 2, &w, a) == PS_EINPUT &&
               strstr(ps_errmsg(), "parasol calibrate"), "calibrated without weights: '%s'",
               ps_errmsg());
  free(a); free(b);
  model_destroy(&m);
  return 0;
}

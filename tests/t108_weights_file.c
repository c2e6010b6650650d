/* t108_weights_file: the weights file round-trips through write/read (creating its
 * directories under XDG_CACHE_HOME), partial files keep the built-in costs for the rest,
 * malformed lines are refused with file:line and what was expected, a missing default file
 * means built-in defaults while a missing named file is an error, and 'calibrated' picks the
 * cached file up. */
#include "lib/synth_util.h"
#include <unistd.h>

static void write_text(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  SYNTH_ASSERT(f, "cannot write %s", path);
  fputs(text, f);
  fclose(f);
}

int main(void)
{
  char dir[] = "/tmp/t108_XXXXXX";
  SYNTH_ASSERT(mkdtemp(dir), "mkdtemp");
  char cache[256], path[300];
  snprintf(cache, sizeof cache, "%s/cache", dir);
  setenv("XDG_CACHE_HOME", cache, 1);
  balance_weights d, w, r;
  balance_weights_default(&d);
  SYNTH_ASSERT(balance_weights_read(NULL, &r) == 0 && strcmp(r.source, "built-in defaults") == 0,
               "missing default file: %s", ps_errmsg());
  w = d;
  for (int t = 0; t < ELEM_NTYPES; t++) w.cost[t] = 1.5 + 10 * t;
  for (int t = 0; t < 3; t++) w.cost_wrinkle[t] = 100.25 + t;
  snprintf(w.source, sizeof w.source, "t108");
  SYNTH_ASSERT(balance_weights_write(NULL, &w) == 0, "write: %s", ps_errmsg());
  snprintf(path, sizeof path, "%s/parasol/weights", cache);
  SYNTH_ASSERT(access(path, R_OK) == 0, "%s not created", path);
  SYNTH_ASSERT(balance_weights_read(NULL, &r) == 0, "read back: %s", ps_errmsg());
  for (int t = 0; t < ELEM_NTYPES; t++) SYNTH_ASSERT(r.cost[t] == w.cost[t], "type %d: %g", t, r.cost[t]);
  for (int t = 0; t < 3; t++) SYNTH_ASSERT(r.cost_wrinkle[t] == w.cost_wrinkle[t], "wrinkle %d", t);
  SYNTH_ASSERT(strstr(r.source, "parasol/weights"), "source '%s'", r.source);

  /* calibrated reads the cache; weighted with the same weights gives the same answer */
  model m;
  synth_g12(&m);
  int *a = malloc((size_t)m.nelem * sizeof *a), *b = malloc((size_t)m.nelem * sizeof *b);
  SYNTH_ASSERT(balance_partition(&m, "calibrated", 4, &d, a) == 0, "calibrated: %s", ps_errmsg());
  SYNTH_ASSERT(balance_partition(&m, "weighted", 4, &r, b) == 0, "weighted: %s", ps_errmsg());
  SYNTH_ASSERT(memcmp(a, b, (size_t)m.nelem * sizeof *a) == 0, "calibrated != weighted(file)");
  free(a); free(b);
  model_destroy(&m);

  snprintf(path, sizeof path, "%s/partial", dir);
  write_text(path, "# only two\nM3D9 5000   # trailing comment\n\n  t3d2 50\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == 0, "partial: %s", ps_errmsg());
  SYNTH_ASSERT(r.cost[ELEM_M3D9] == 5000 && r.cost[ELEM_T3D2] == 50 && r.cost[ELEM_M3D3] == d.cost[ELEM_M3D3],
               "partial values");
  write_text(path, "M3D9 5000\nM3D8 12\nm3d6_wrinkle 7\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == 0 && r.cost[ELEM_M3D8] == 12 && r.cost_wrinkle[ELEM_M3D6] == 7 &&
               r.cost[ELEM_M3D6] == d.cost[ELEM_M3D6], "M3D8, M3D6_WRINKLE: %s", ps_errmsg());
  write_text(path, "M3D9 5000\nM3D7 12\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == PS_EINPUT && strstr(ps_errmsg(), ":2: unknown element type 'M3D7'"),
               "unknown type: %s", ps_errmsg());
  write_text(path, "M3D9 -1\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == PS_EINPUT && strstr(ps_errmsg(), ":1: expected 'TYPE ns'"),
               "negative: %s", ps_errmsg());
  write_text(path, "M3D9 10 20\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == PS_EINPUT, "extra field accepted");
  write_text(path, "# nothing\n");
  SYNTH_ASSERT(balance_weights_read(path, &r) == PS_EINPUT && strstr(ps_errmsg(), "no weights"), "empty: %s",
               ps_errmsg());
  snprintf(path, sizeof path, "%s/missing", dir);
  SYNTH_ASSERT(balance_weights_read(path, &r) == PS_EINPUT && strstr(ps_errmsg(), "cannot read"),
               "missing named file: %s", ps_errmsg());
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  SYNTH_ASSERT(system(cmd) == 0, "cleanup");
  return 0;
}

/* t107_report_csv: `parasol partition --csv` output: the header starts with exactly the
 * columns the experiments read, one row per (strategy, parts), every row has as many fields
 * as the header, and the figures in a row agree with balance_quality_compute. Unknown
 * strategies are refused with the list of known ones; the table mode runs. With one strategy
 * and one part count the table ends with the per-rank table: a column per element type under
 * its name, and each type's column sums over the ranks to the model's count of that type. */
#include "lib/synth_util.h"

int main(void)
{
  model m;
  synth_g12(&m);
  balance_weights w;
  balance_weights_default(&w);
  int parts[] = {2, 8, 32};
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  SYNTH_ASSERT(balance_report(&m, parts, 3, "block,weighted,multi", 1, &w, f) == 0, "%s", ps_errmsg());
  fclose(f);
  const char *want = "strategy,parts,cost_imbalance,count_imbalance,node_imbalance,edge_cut,"
                     "max_neighbors,bytes_per_exchange";
  SYNTH_ASSERT(strncmp(buf, want, strlen(want)) == 0 && (buf[strlen(want)] == ',' ||
               buf[strlen(want)] == '\n'), "CSV header: %.200s", buf);
  int nlines = 0, hfields = 0;
  char *save, *line = strtok_r(buf, "\n", &save);
  int *part = malloc((size_t)m.nelem * sizeof *part);
  while (line) {
    int fields = 1, inq = 0;
    for (char *c = line; *c; c++) { if (*c == '"') inq = !inq; else if (*c == ',' && !inq) fields++; }
    if (nlines == 0) hfields = fields;
    else {
      SYNTH_ASSERT(fields == hfields, "row %d has %d fields, header %d: %s", nlines, fields, hfields, line);
      char strat[32];
      int P, nb;
      double ci, ki, ni;
      long long cut, bytes;
      SYNTH_ASSERT(sscanf(line, "%31[^,],%d,%lf,%lf,%lf,%lld,%d,%lld", strat, &P, &ci, &ki, &ni, &cut, &nb,
                          &bytes) == 8, "cannot parse row: %s", line);
      SYNTH_ASSERT(balance_partition(&m, strat, P, &w, part) == 0, "%s", ps_errmsg());
      balance_quality q;
      SYNTH_ASSERT(balance_quality_compute(&m, part, P, &w, &q) == 0, "%s", ps_errmsg());
      SYNTH_ASSERT(fabs(ci - q.cost_imbalance) < 1e-5 && fabs(ki - q.count_imbalance) < 1e-5 &&
                   fabs(ni - q.node_imbalance) < 1e-5 && cut == q.edge_cut && nb == q.max_neighbors &&
                   bytes == q.bytes_per_exchange, "row disagrees with quality: %s", line);
      balance_quality_destroy(&q);
    }
    nlines++;
    line = strtok_r(NULL, "\n", &save);
  }
  SYNTH_ASSERT(nlines == 1 + 3 * 3, "%d lines, want 10", nlines);
  free(buf); free(part);
  f = fopen("/dev/null", "w");
  SYNTH_ASSERT(balance_report(&m, parts, 3, "bogus", 1, &w, f) == PS_EINPUT &&
               strstr(ps_errmsg(), "unknown strategy 'bogus'"), "bogus: %s", ps_errmsg());
  SYNTH_ASSERT(balance_report(&m, parts, 3, "all", 0, &w, f) == 0, "table all: %s", ps_errmsg());
  fclose(f);

  /* the per-rank table of one partition (weighted, 8 parts) */
  f = open_memstream(&buf, &len);
  SYNTH_ASSERT(balance_report(&m, parts + 1, 1, "weighted", 0, &w, f) == 0, "table: %s", ps_errmsg());
  fclose(f);
  static const char *const tn[ELEM_NTYPES] = {"M3D3", "M3D4", "M3D9", "M3D6", "M3D8", "T3D2", "MASS"};
  gidx cnt[ELEM_NTYPES];
  model_type_counts(&m, cnt);
  char *h = strstr(buf, "\n rank ");
  SYNTH_ASSERT(h, "no per-rank table in: %.400s", buf);
  h++;
  int col[ELEM_NTYPES], ncol = 0;   /* the field index of each type's name in the header */
  {
    char hdr[512];
    size_t n = strcspn(h, "\n");
    SYNTH_ASSERT(n < sizeof hdr, "header too long");
    memcpy(hdr, h, n); hdr[n] = 0;
    for (int t = 0; t < ELEM_NTYPES; t++) col[t] = -1;
    int k = 0;
    for (char *sv, *tok = strtok_r(hdr, " ", &sv); tok; tok = strtok_r(NULL, " ", &sv), k++)
      for (int t = 0; t < ELEM_NTYPES; t++) if (!strcmp(tok, tn[t])) { col[t] = k; ncol++; }
  }
  SYNTH_ASSERT(ncol == ELEM_NTYPES, "per-rank header names %d of the %d element types: %.200s", ncol, ELEM_NTYPES, h);
  long long sum[ELEM_NTYPES] = {0};
  int rows = 0;
  for (char *sv, *l = strtok_r(strchr(h, '\n') + 1, "\n", &sv); l; l = strtok_r(NULL, "\n", &sv), rows++) {
    if (!(l[strspn(l, " ")] >= '0' && l[strspn(l, " ")] <= '9')) break;   /* the notes after the table */
    long long v[16];
    int k = 0;
    for (char *sv2, *tok = strtok_r(l, " ", &sv2); tok && k < 16; tok = strtok_r(NULL, " ", &sv2)) v[k++] = atoll(tok);
    for (int t = 0; t < ELEM_NTYPES; t++) { SYNTH_ASSERT(col[t] < k, "short row"); sum[t] += v[col[t]]; }
  }
  SYNTH_ASSERT(rows == parts[1], "%d per-rank rows, want %d", rows, parts[1]);
  for (int t = 0; t < ELEM_NTYPES; t++)
    SYNTH_ASSERT(sum[t] == (long long)cnt[t], "per-rank column %s sums to %lld, the model has %lld", tn[t], sum[t], (long long)cnt[t]);
  free(buf);
  model_destroy(&m);
  return 0;
}

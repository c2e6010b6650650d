/* report.c: the partition report of `parasol partition` — a table or CSV over strategies
 * and part counts, and the per-rank table of one partition. */
#include "internal.h"
#include "error.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

static const char *const report_type_names[ELEM_NTYPES] = {"M3D3", "M3D4", "M3D9", "M3D6", "M3D8", "T3D2", "MASS"};

double balance_cost_bound(const model *m, const balance_weights *w, int nparts)
{
  gidx cnt[ELEM_NTYPES + ELEM_NMEMB] = {0};
  double total = 0, cls[ELEM_NTYPES + ELEM_NMEMB] = {0};
  for (gidx e = 0; e < m->nelem; e++) {
    int c = balance_elem_costclass(m, e);
    cnt[c]++;
    cls[c] = balance_elem_cost(m, w, e);
    total += cls[c];
  }
  if (total <= 0 || nparts < 1) return 1.0;
  double avg = total / nparts, lb = avg;
  for (int c = 0; c < ELEM_NTYPES + ELEM_NMEMB; c++) {
    double need = (double)((cnt[c] + nparts - 1) / nparts) * cls[c];
    if (need > lb) lb = need;
  }
  return lb / avg;
}

/* The notes printed under the table: a string that grows as they come (a report over many
 * part counts or strategies can hold any number of them; no fixed buffer to overrun). */
typedef struct { char *s; size_t len, cap; } report_text;

static void report_text_add(report_text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void report_text_add(report_text *t, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  if (k <= 0) return;
  if (t->len + (size_t)k + 1 > t->cap) {
    t->cap = 2 * (t->len + (size_t)k + 1);
    t->s = ps_realloc(t->s, t->cap);
  }
  va_start(ap, fmt);
  vsnprintf(t->s + t->len, t->cap - t->len, fmt, ap);
  va_end(ap);
  t->len += (size_t)k;
}

/* Split "a,b,c" or "all" into strategy names (validated against the table). */
static int report_parse_strategies(const char *spec, const char **list, int cap, int *n)
{
  const char *const *names = balance_strategy_names();
  *n = 0;
  if (!spec || strcasecmp(spec, "all") == 0) {
    for (int i = 0; names[i] && *n < cap; i++) list[(*n)++] = names[i];
    return 0;
  }
  const char *p = spec;
  while (*p) {
    const char *q = strchr(p, ',');
    size_t len = q ? (size_t)(q - p) : strlen(p);
    int k = -1;
    for (int i = 0; names[i]; i++)
      if (strlen(names[i]) == len && strncasecmp(names[i], p, len) == 0) k = i;
    if (k < 0) {
      report_text known = {0};
      for (int i = 0; names[i]; i++) report_text_add(&known, "%s%s", i ? ", " : "", names[i]);
      int e = ps_error(PS_EINPUT, "--strategy: unknown strategy '%.*s' (known: %s, or all)",
                       (int)(len > 64 ? 64 : len), p, known.s ? known.s : "");
      free(known.s);
      return e;
    }
    CHECK(*n < cap, PS_EINPUT, "--strategy: too many strategies");
    list[(*n)++] = names[k];
    p += len + (q ? 1 : 0);
  }
  CHECK(*n > 0, PS_EINPUT, "--strategy: empty list");
  return 0;
}

static void report_csv_note(FILE *out, const char *note)
{
  fputc('"', out);
  for (const char *c = note; *c; c++) fputc(*c == '"' ? '\'' : *c, out);
  fputc('"', out);
}

void balance_report_ranks(const model *m, const int *part, int nparts,
                          const balance_weights *w, FILE *out)
{
  balance_weights def;
  if (!w) { balance_weights_default(&def); w = &def; }
  long long *tc = ps_calloc((size_t)nparts * ELEM_NTYPES, sizeof *tc);
  for (gidx e = 0; e < m->nelem; e++) tc[(size_t)part[e] * ELEM_NTYPES + m->etype[e]]++;
  balance_quality q;
  if (balance_quality_compute(m, part, nparts, w, &q)) {
    fprintf(out, "per-rank report failed: %s\n", ps_errmsg());
    free(tc);
    return;
  }
  double total = 0;
  for (int p = 0; p < nparts; p++) total += q.part_cost[p];
  fprintf(out, "%5s", "rank");
  for (int t = 0; t < ELEM_NTYPES; t++) fprintf(out, " %7s", report_type_names[t]);
  fprintf(out, " %9s %7s %8s %8s %5s\n", "cost(us)", "share", "owned", "ghost", "nbrs");
  for (int p = 0; p < nparts; p++) {
    fprintf(out, "%5d", p);
    for (int t = 0; t < ELEM_NTYPES; t++) fprintf(out, " %7lld", tc[(size_t)p * ELEM_NTYPES + t]);
    fprintf(out, " %9.1f %6.2f%% %8lld %8lld %5d\n", q.part_cost[p] * 1e-3,
            total > 0 ? 100.0 * q.part_cost[p] / total : 0.0, q.part_owned[p], q.part_ghost[p],
            q.part_neighbors[p]);
  }
  balance_quality_destroy(&q);
  free(tc);
}

int balance_report(const model *m, const int *parts, int nparts_list, const char *strategies,
                   int csv, const balance_weights *w, FILE *out)
{
  const char *list[32];
  int ns;
  CALL(report_parse_strategies(strategies, list, 32, &ns));
  CHECK(nparts_list >= 1, PS_EINPUT, "--parts: empty list");
  for (int i = 0; i < nparts_list; i++)
    CHECK(parts[i] >= 1, PS_EINPUT, "--parts: %d is not a positive number of ranks", parts[i]);
  balance_weights def;
  if (!w) { balance_weights_default(&def); w = &def; }
  gidx cnt[ELEM_NTYPES];
  model_type_counts(m, cnt);
  if (csv) {
    fprintf(out, "strategy,parts,cost_imbalance,count_imbalance,node_imbalance,edge_cut,"
                 "max_neighbors,bytes_per_exchange,weighted_edge_cut,cost_bound,max_rank");
    for (int t = 0; t < ELEM_NTYPES; t++) fprintf(out, ",max_%s", report_type_names[t]);
    fprintf(out, ",max_owned,max_ghost,total_ghost,seconds,note\n");
  } else {
    fprintf(out, "partition report: %s: %lld elements (", m->path[0] ? m->path : "model",
            (long long)m->nelem);
    for (int t = 0, first = 1; t < ELEM_NTYPES; t++)
      if (cnt[t]) { fprintf(out, "%s%s %lld", first ? "" : ", ", report_type_names[t], (long long)cnt[t]); first = 0; }
    fprintf(out, "), %lld nodes\ncost model (ns per element evaluation, %s):", (long long)m->nnode,
            w->source);
    for (int t = 0; t < ELEM_NTYPES; t++) fprintf(out, " %s %.4g", report_type_names[t], w->cost[t]);
    for (int t = 0; t < ELEM_NMEMB; t++) fprintf(out, " %s+wrinkle %.4g", report_type_names[t], w->cost_wrinkle[t]);
    fprintf(out, "\ncost = predicted element cost max/avg (weighted), bound = the best any "
                 "partition can do with these elements;\ncount = elements max/avg (unweighted), "
                 "nodes = owned nodes max/avg, cut = dual-graph edges cut (wcut: cost-weighted),\n"
                 "bytes = max over ranks of bytes sent+received in one localize (3 doubles per "
                 "ghost node); heaviest = counts per type on the most loaded rank\n\n");
    fprintf(out, "%-10s %5s %6s %6s %6s %6s %7s %9s %4s %9s  %-28s %7s\n", "strategy", "parts",
            "cost", "bound", "count", "nodes", "cut", "wcut", "nbrs", "bytes", "heaviest rank: type counts", "time");
  }
  report_text notes = {0};
  char skipped_msg[2048] = "";
  int skipped_code = 0;
  int *part = ps_malloc((size_t)m->nelem * sizeof *part);
  for (int si = 0; si < ns; si++)
    for (int pi = 0; pi < nparts_list; pi++) {
      int P = parts[pi];
      struct timespec t0, t1;
      clock_gettime(CLOCK_MONOTONIC, &t0);
      int s = balance_partition(m, list[si], P, w, part);
      clock_gettime(CLOCK_MONOTONIC, &t1);
      double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
      char note[2300];
      if (s) {   /* one strategy that cannot run (no calibration, too many parts) is a note */
        snprintf(note, sizeof note, "%s at %d parts skipped: %s", list[si], P, ps_errmsg());
        if (s == skipped_code && strcmp(ps_errmsg(), skipped_msg) == 0) continue;  /* said once */
        skipped_code = s;
        snprintf(skipped_msg, sizeof skipped_msg, "%s", ps_errmsg());
        if (csv) fprintf(stderr, "parasol partition: %s\n", note);
        else report_text_add(&notes, "%s\n", note);
        continue;
      }
      snprintf(note, sizeof note, "%s", balance_note());
      balance_quality q;
      int qs = balance_quality_compute(m, part, P, w, &q);
      if (qs) { free(part); free(notes.s); return qs; }
      long long mo = 0, mg = 0, tg = 0;
      for (int p = 0; p < P; p++) {
        if (q.part_owned[p] > mo) mo = q.part_owned[p];
        if (q.part_ghost[p] > mg) mg = q.part_ghost[p];
        tg += q.part_ghost[p];
      }
      double bound = balance_cost_bound(m, w, P);
      if (csv) {
        fprintf(out, "%s,%d,%.6f,%.6f,%.6f,%lld,%d,%lld,%.6g,%.6f,%d", list[si], P,
                q.cost_imbalance, q.count_imbalance, q.node_imbalance, q.edge_cut, q.max_neighbors,
                q.bytes_per_exchange, q.weighted_edge_cut, bound, q.max_rank);
        for (int t = 0; t < ELEM_NTYPES; t++) fprintf(out, ",%lld", q.max_counts[t]);
        fprintf(out, ",%lld,%lld,%lld,%.6f,", mo, mg, tg, secs);
        report_csv_note(out, note);
        fputc('\n', out);
      } else {
        char heavy[ELEM_NTYPES * 24] = "";   /* "/" + at most 20 digits and a sign per type */
        size_t hl = 0;
        for (int t = 0; t < ELEM_NTYPES; t++)
          if (cnt[t] && hl < sizeof heavy) {
            int k = snprintf(heavy + hl, sizeof heavy - hl, "%s%lld", hl ? "/" : "", q.max_counts[t]);
            if (k > 0) hl += (size_t)k;
          }
        fprintf(out, "%-10s %5d %6.3f %6.3f %6.3f %6.3f %7lld %9.3g %4d %9lld  %-28s %6.3fs%s\n",
                list[si], P, q.cost_imbalance, bound, q.count_imbalance, q.node_imbalance,
                q.edge_cut, q.weighted_edge_cut, q.max_neighbors, q.bytes_per_exchange, heavy, secs,
                note[0] ? " *" : "");
        if (note[0]) report_text_add(&notes, "* %s, %d parts: %s\n", list[si], P, note);
      }
      balance_quality_destroy(&q);
      if (!csv && ns == 1 && nparts_list == 1) {
        fputc('\n', out);
        balance_report_ranks(m, part, P, w, out);
      }
    }
  free(part);
  if (!csv && notes.len) fprintf(out, "\n%s", notes.s);
  free(notes.s);
  if (!csv) {
    fprintf(out, "\nheaviest-rank counts are in type order:");
    for (int t = 0; t < ELEM_NTYPES; t++) if (cnt[t]) fprintf(out, " %s", report_type_names[t]);
    fputc('\n', out);
  }
  return ferror(out) ? ps_error(PS_EINPUT, "partition report: write failed") : 0;
}

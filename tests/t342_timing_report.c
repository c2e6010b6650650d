/* NP: 1 2 */
/* t342_timing_report: timing_report under MPI (1 and 2 ranks). The JSON file is valid
 * JSON with the required keys in order; the Table 2 phases come first in study order, nested
 * phases name their parent, "Total" is the last phase; min/avg/max are over ranks (rank r
 * burns (r+1) x 0.03 s in GMRES); iteration counts are the max, messages the sum over
 * ranks; the table says CPU sums all threads and shows the per-rank measured-vs-predicted
 * element share and thread imbalance. An unwritable JSON path is PS_EINPUT on every rank,
 * with a message naming the path. */
#include <mpi.h>
#include <string.h>
#include <unistd.h>
#include "timing_test.h"

/* ---- a minimal JSON validator: returns the end of the value at s, NULL if malformed */
static const char *ws(const char *s) { while (*s == ' ' || *s == '\n' || *s == '\t' || *s == '\r') s++; return s; }
static const char *value(const char *s);
static const char *string(const char *s)
{
  if (*s++ != '"') return NULL;
  for (; *s && *s != '"'; s++) if (*s == '\\' && !*++s) return NULL;
  return *s == '"' ? s + 1 : NULL;
}
static const char *value(const char *s)
{
  s = ws(s);
  if (*s == '"') return string(s);
  if (*s == '{' || *s == '[') {
    char close = *s == '{' ? '}' : ']';
    s = ws(s + 1);
    if (*s == close) return s + 1;
    for (;;) {
      if (close == '}') {
        if (!(s = string(ws(s)))) return NULL;
        s = ws(s);
        if (*s++ != ':') return NULL;
      }
      if (!(s = value(s))) return NULL;
      s = ws(s);
      if (*s == close) return s + 1;
      if (*s++ != ',') return NULL;
    }
  }
  if (!strncmp(s, "null", 4) || !strncmp(s, "true", 4)) return s + 4;
  if (!strncmp(s, "false", 5)) return s + 5;
  char *e;
  strtod(s, &e);
  return e > s ? e : NULL;
}

/* value of "key": number after position s */
static double num_after(const char *s, const char *key)
{
  const char *k = strstr(s, key);
  if (!k) FAIL("JSON lacks %s", key);
  return atof(k + strlen(key));
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);

  timing_reset();
  timing_start(PH_TOTAL);
  timing_start(PH_SETUP); test_spin_cpu(0.01); timing_stop(PH_SETUP);
  for (int it = 0; it < 3; it++) {
    timing_start(PH_MATRICES);
    timing_start(PH_MAT_MEMBRANE); test_spin_cpu(0.01 * (rank + 1)); timing_stop(PH_MAT_MEMBRANE);
    timing_stop(PH_MATRICES);
  }
  timing_start(PH_GMRES);
  test_spin_cpu(0.03 * (rank + 1));
  timing_start(PH_GMRES_REDUCE);
  timing_wait_begin();
  MPI_Barrier(MPI_COMM_WORLD);
  timing_wait_end();
  timing_stop(PH_GMRES_REDUCE);
  timing_stop(PH_GMRES);
  timing_count(CNT_STEPS, 4);
  timing_count(CNT_GMRES, 17);
  timing_count(CNT_MESSAGES, rank + 1);
  double thr[2] = { 0.02, 0.03 };
  timing_thread_cpu(2, thr);
  timing_stop(PH_TOTAL);

  timing_info info = { size, 2, 1, "metis", "deck \"q\".inp", 10, 8, 24, { 0, 8, 0, 0, 0 }, 1e-4, 4, 1.0 / size, 5,
                       { {"precond", "jacobi"}, {"forcing", "ew"}, {"product", "assembled"}, {"tangent", "kept"}, {"mass", "consistent"} } };
  char path[256];
  snprintf(path, sizeof path, "/tmp/parasol_t342_%d_%ld.json", size, (long)getpid());
  char table[16384] = "";
  FILE *out = fmemopen(table, sizeof table - 1, "w");
  int rc = timing_report(&info, rank == 0 ? out : NULL, path);
  fclose(out);
  if (rc) FAIL("rank %d: report failed: %s", rank, ps_errmsg());

  if (rank == 0) {
    FILE *f = fopen(path, "r");
    if (!f) FAIL("JSON %s not written", path);
    static char js[65536];
    size_t n = fread(js, 1, sizeof js - 1, f);
    js[n] = 0;
    fclose(f);
    remove(path);
    const char *end = value(js);
    if (!end || *ws(end)) FAIL("not valid JSON:\n%s", js);
    const char *keys[] = { "\"ranks\"", "\"threads\"", "\"strategy\"", "\"precond\"", "\"forcing\": \"ew\"",
                           "\"product\": \"assembled\"", "\"deck\"", "\"model\"",
                           "\"nodes\"", "\"elements\"", "\"equations\"", "\"M3D3\"", "\"M3D4\"", "\"dt\"", "\"steps\"",
                           "\"phases\"", "\"counts\"", "\"newton_iterations\"", "\"gmres_iterations\"",
                           "\"messages\"", "\"bytes\"", "\"cutbacks\"", "\"amg_setups\"" };
    const char *at = js;
    for (size_t k = 0; k < sizeof keys / sizeof *keys; k++) {
      const char *p = strstr(at, keys[k]);
      if (!p) FAIL("JSON lacks %s after the previous keys:\n%s", keys[k], js);
      at = p;
    }
    if ((int)num_after(js, "\"ranks\": ") != size) FAIL("ranks wrong");
    const char *ph = strstr(js, "\"phases\""), *cn = strstr(js, "\"counts\"");
    const char *table2[] = { "FE model setup", "Communication setup", "Newmark operation",
                             "Matrices generation and assemblage", "GMRES solver", "Convergence check",
                             "Input/output", "Initial acceleration calculation" };
    at = ph;
    for (int k = 0; k < 8; k++) {
      char want[80];
      snprintf(want, sizeof want, "{\"name\": \"%s\"", table2[k]);
      const char *p = strstr(at, want);
      if (!p || p > cn) FAIL("phase %s missing or out of order", table2[k]);
      const char *next = strstr(at, "{\"name\"");
      if (next != p) FAIL("phase %s is not entry %d", table2[k], k);
      at = p + 1;
    }
    const char *last = NULL;
    for (const char *p = strstr(ph, "{\"name\""); p && p < cn; p = strstr(p + 1, "{\"name\"")) last = p;
    if (!last || strncmp(last, "{\"name\": \"Total\"", 16)) FAIL("Total is not the last phase");
    const char *mem = strstr(ph, "{\"name\": \"membrane kernels\"");
    if (!mem || !strstr(mem, "\"parent\": \"Matrices generation and assemblage\"")) FAIL("membrane phase lacks its parent");
    if (num_after(mem, "\"calls\": ") != 3) FAIL("membrane calls %g, want 3", num_after(mem, "\"calls\": "));
    const char *gm = strstr(ph, "{\"name\": \"GMRES solver\"");
    double gmin = num_after(gm, "\"cpu_min\": "), gmax = num_after(gm, "\"cpu_max\": "), gavg = num_after(gm, "\"cpu_avg\": ");
    NEAR("GMRES cpu_min", gmin, 0.03, 0.012);
    NEAR("GMRES cpu_max", gmax, 0.03 * size, 0.015 * size);
    NEAR("GMRES cpu_avg", gavg, 0.03 * (size + 1) / 2.0, 0.015 * size);
    if (num_after(cn, "\"steps\": ") != 4 || num_after(cn, "\"gmres_iterations\": ") != 17)
      FAIL("steps / GMRES iterations not the per-run values");
    if (num_after(cn, "\"messages\": ") != size * (size + 1) / 2) FAIL("messages not summed over ranks");
    if (!strstr(js, "\"deck\": \"deck \\\"q\\\".inp\"")) FAIL("deck name not escaped");

    if (!strstr(table, "summed over all threads")) FAIL("table does not say CPU sums all threads:\n%s", table);
    if (!strstr(table, "  membrane kernels")) FAIL("nested phase not indented:\n%s", table);
    if (!strstr(table, "predicted") || !strstr(table, "thr imbal")) FAIL("per-rank block missing:\n%s", table);
    if (!strstr(table, "GMRES iterations 17")) FAIL("counts missing:\n%s", table);
  }

  /* unwritable path: every rank gets the error */
  rc = timing_report(&info, NULL, "/nonexistent-dir/sub/timing.json");
  if (rc != PS_EINPUT) FAIL("rank %d: unwritable JSON gave %d, want PS_EINPUT", rank, rc);
  if (!strstr(ps_errmsg(), "/nonexistent-dir/sub/timing.json")) FAIL("rank %d: message '%s' lacks the path", rank, ps_errmsg());
  MPI_Finalize();
  return 0;
}

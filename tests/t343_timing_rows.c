/* t343_timing_rows: when the driver times every top-level section and Total from start to
 * end, the Table 2 rows add up to Total within a few percent (CPU and wall), and the
 * report says so. */
#include <string.h>
#include "timing_test.h"

int main(void)
{
  timing_reset();
  timing_start(PH_TOTAL);
  for (int p = 0; p < PH_TOTAL; p++) {
    timing_start((phase_id)p);
    test_spin_cpu(0.01 * (p + 1));
    if (p == PH_GMRES) { timing_start(PH_GMRES_MATVEC); test_spin_cpu(0.01); timing_stop(PH_GMRES_MATVEC); }
    timing_stop((phase_id)p);
  }
  timing_stop(PH_TOTAL);
  double rc = 0, rw = 0;
  for (int p = 0; p < PH_TOTAL; p++) { rc += timing_cpu((phase_id)p); rw += timing_wall((phase_id)p); }
  if (fabs(rc / timing_cpu(PH_TOTAL) - 1) > 0.03) FAIL("rows CPU %.4f vs Total %.4f", rc, timing_cpu(PH_TOTAL));
  if (fabs(rw / timing_wall(PH_TOTAL) - 1) > 0.03) FAIL("rows wall %.4f vs Total %.4f", rw, timing_wall(PH_TOTAL));

  char buf[8192] = "";
  FILE *f = fmemopen(buf, sizeof buf - 1, "w");
  if (timing_report(NULL, f, NULL)) FAIL("report failed: %s", ps_errmsg());
  fclose(f);
  const char *s = strstr(buf, "Table 2 rows sum to ");
  if (!s) FAIL("report lacks the rows-vs-Total line:\n%s", buf);
  double pc = atof(s + strlen("Table 2 rows sum to "));
  if (fabs(pc - 100) > 3) FAIL("report says rows are %.1f%% of Total", pc);
  if (!strstr(buf, "operator products (K_eff x)")) FAIL("nested phase missing from the table:\n%s", buf);
  if (strstr(buf, "cable kernels")) FAIL("a nested phase that never ran is printed:\n%s", buf);
  return 0;
}

/* t340_timing_nest: phases nest on a stack; a nested phase's time is inside its parent's;
 * CPU follows the CPU clock and wall the elapsed time (a sleep costs wall, not CPU); a phase
 * re-entered while running is timed once; names and parents are the Table 2 tree; an
 * unmatched stop is ignored without damage; Total falls back to the time since reset. */
#include <string.h>
#include "timing_test.h"

int main(void)
{
  const char *table2[] = { "FE model setup", "Communication setup", "Newmark operation",
                           "Matrices generation and assemblage", "GMRES solver", "Convergence check",
                           "Input/output", "Initial acceleration calculation", "Total" };
  for (int p = 0; p <= PH_TOTAL; p++) {
    if (strcmp(timing_phase_name((phase_id)p), table2[p])) FAIL("phase %d is '%s'", p, timing_phase_name((phase_id)p));
    if (timing_phase_parent((phase_id)p) != PH_COUNT) FAIL("Table 2 row %d has a parent", p);
  }
  for (int p = PH_TOTAL + 1; p < PH_COUNT; p++) {
    phase_id par = timing_phase_parent((phase_id)p);
    if (par != PH_MATRICES && par != PH_GMRES) FAIL("nested phase %s has parent %d", timing_phase_name((phase_id)p), par);
    if (!strcmp(timing_phase_name((phase_id)p), "unknown phase")) FAIL("phase %d has no name", p);
  }
  if (timing_phase_parent(PH_MAT_CABLE) != PH_MATRICES || timing_phase_parent(PH_GMRES_HALO) != PH_GMRES)
    FAIL("wrong parents");

  timing_reset();
  timing_start(PH_MATRICES);
  test_spin_cpu(0.02);
  timing_start(PH_MAT_MEMBRANE);
  test_spin_cpu(0.05);
  test_sleep(0.05);
  timing_stop(PH_MAT_MEMBRANE);
  timing_start(PH_MAT_MEMBRANE);      /* second call */
  timing_stop(PH_MAT_MEMBRANE);
  timing_stop(PH_MATRICES);

  NEAR("membrane CPU", timing_cpu(PH_MAT_MEMBRANE), 0.05, 0.015);
  if (timing_wall(PH_MAT_MEMBRANE) < 0.099) FAIL("membrane wall %.4f < CPU spin + sleep", timing_wall(PH_MAT_MEMBRANE));
  NEAR("matrices CPU", timing_cpu(PH_MATRICES), 0.07, 0.02);
  if (timing_cpu(PH_MATRICES) < timing_cpu(PH_MAT_MEMBRANE)) FAIL("child CPU exceeds parent");
  if (timing_wall(PH_MATRICES) < timing_wall(PH_MAT_MEMBRANE)) FAIL("child wall exceeds parent");
  if (timing_cpu(PH_GMRES) != 0 || timing_wall(PH_GMRES) != 0) FAIL("a phase never started has time");

  /* re-entry: timed once */
  timing_start(PH_GMRES);
  timing_start(PH_GMRES);
  test_spin_cpu(0.03);
  timing_stop(PH_GMRES);
  double mid = timing_cpu(PH_GMRES);  /* still running: counts up to now */
  timing_stop(PH_GMRES);
  NEAR("re-entered GMRES CPU", timing_cpu(PH_GMRES), 0.03, 0.012);
  if (mid < 0.025) FAIL("running phase reads %.4f, want its time so far", mid);

  /* an unmatched stop is ignored (one warning on stderr) */
  double before = timing_cpu(PH_IO);
  fflush(stderr);
  FILE *keep = stderr;
  stderr = fopen("/dev/null", "w");    /* the expected warning: keep the test silent */
  timing_stop(PH_IO);
  fclose(stderr);
  stderr = keep;
  if (timing_cpu(PH_IO) != before) FAIL("unmatched stop changed the phase");

  /* Total without a start: time since reset, includes everything above */
  if (timing_wall(PH_TOTAL) < timing_wall(PH_MATRICES) + timing_wall(PH_GMRES))
    FAIL("Total %.4f below the rows", timing_wall(PH_TOTAL));

  timing_count(CNT_GMRES, 5);
  timing_count(CNT_GMRES, 7);
  if (timing_counter(CNT_GMRES) != 12) FAIL("counter %g, want 12", timing_counter(CNT_GMRES));
  timing_reset();
  if (timing_counter(CNT_GMRES) != 0 || timing_cpu(PH_MATRICES) != 0) FAIL("reset left values");
  return 0;
}

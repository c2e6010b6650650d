/* t341_timing_wait: CPU burnt between timing_wait_begin and timing_wait_end (an MPI wait
 * that spins) is removed from the CPU time of EVERY phase on the stack and kept in
 * timing_wait_cpu; the wall time still includes it; nested waits count once; a wait
 * outside any phase touches no phase. */
#include "timing_test.h"

int main(void)
{
  timing_reset();
  timing_start(PH_TOTAL);
  timing_start(PH_GMRES);
  timing_start(PH_GMRES_HALO);
  test_spin_cpu(0.04);            /* compute */
  timing_wait_begin();
  test_spin_cpu(0.10);            /* a spinning wait */
  timing_wait_begin();            /* nested (a wrapper inside a wrapper) */
  test_spin_cpu(0.02);
  timing_wait_end();
  timing_wait_end();
  test_spin_cpu(0.01);
  timing_stop(PH_GMRES_HALO);
  test_spin_cpu(0.02);
  timing_stop(PH_GMRES);
  timing_wait_begin();
  test_spin_cpu(0.05);            /* waiting under Total only */
  timing_wait_end();
  timing_stop(PH_TOTAL);

  NEAR("halo CPU", timing_cpu(PH_GMRES_HALO), 0.05, 0.015);
  NEAR("GMRES CPU", timing_cpu(PH_GMRES), 0.07, 0.02);
  NEAR("Total CPU", timing_cpu(PH_TOTAL), 0.07, 0.025);
  NEAR("wait CPU", timing_wait_cpu(), 0.17, 0.03);
  if (timing_wall(PH_GMRES_HALO) < 0.169) FAIL("halo wall %.4f lost the wait", timing_wall(PH_GMRES_HALO));
  if (timing_wall(PH_TOTAL) < 0.239) FAIL("Total wall %.4f lost the waits", timing_wall(PH_TOTAL));

  /* unbalanced end is harmless */
  timing_wait_end();
  double w = timing_wait_cpu();
  test_spin_cpu(0.01);
  if (timing_wait_cpu() != w) FAIL("wait CPU grows outside a wait");
  return 0;
}

/* t345_timing_fine: the fine clock (timing_fine_clock(1): one thread per rank on a core of its
 * own). The nested phases and the waits run on the wall clock, the Table 2 rows and Total on
 * the CPU clock with the waits carved out:
 *   - a nested phase that spins reports its wall time as CPU, a spinning wait inside it is
 *     carved out of it and of its row, as with the CPU clock (t341);
 *   - a nested phase that sleeps reports its wall time (the approximation the fine clock
 *     makes: a busy single thread's CPU clock follows its wall clock), and 0 on the CPU clock
 *     (timing_fine_clock(0), the default);
 *   - a row whose wait slept (no CPU burnt) is not charged a negative CPU time.
 * Tolerances are wide: wall clocks on a loaded machine run ahead of the CPU clock. */
#include "timing_test.h"

int main(void)
{
  timing_reset();
  if (timing_fine_clock_wall()) FAIL("the fine clock is on by default");
  timing_fine_clock(1);
  if (!timing_fine_clock_wall()) FAIL("timing_fine_clock(1) did not switch it on");
  timing_start(PH_TOTAL);
  timing_start(PH_GMRES);
  timing_start(PH_GMRES_HALO);
  test_spin_cpu(0.04);
  timing_wait_begin();
  test_spin_cpu(0.10);            /* a spinning wait */
  timing_wait_end();
  timing_stop(PH_GMRES_HALO);
  test_spin_cpu(0.02);
  timing_stop(PH_GMRES);
  double halo = timing_cpu(PH_GMRES_HALO), gm = timing_cpu(PH_GMRES);
  if (halo < 0.035 || halo > 0.04 + 0.05) FAIL("fine: halo CPU %.4f, want ~0.04 (wall, the wait carved out)", halo);
  if (gm < 0.05 || gm > 0.06 + 0.06) FAIL("fine: GMRES CPU %.4f, want ~0.06", gm);
  if (timing_wall(PH_GMRES_HALO) < 0.139) FAIL("fine: halo wall %.4f lost the wait", timing_wall(PH_GMRES_HALO));

  /* a nested phase that sleeps: its wall time on the fine clock */
  timing_start(PH_MATRICES);
  timing_start(PH_MAT_GATHER);
  test_sleep(0.05);
  timing_stop(PH_MAT_GATHER);
  timing_stop(PH_MATRICES);
  double g = timing_cpu(PH_MAT_GATHER), m = timing_cpu(PH_MATRICES);
  if (g < 0.049) FAIL("fine: a sleeping nested phase reports CPU %.4f, want its wall time >= 0.05", g);
  if (m > 0.02) FAIL("fine: the row above it reports CPU %.4f, want ~0 (the CPU clock)", m);

  /* a row whose wait slept: not negative */
  timing_start(PH_CONVERGENCE);
  test_spin_cpu(0.01);
  timing_wait_begin();
  test_sleep(0.05);
  timing_wait_end();
  timing_stop(PH_CONVERGENCE);
  double cv = timing_cpu(PH_CONVERGENCE);
  if (cv < 0) FAIL("fine: a row whose wait slept reports negative CPU %.4f", cv);
  timing_stop(PH_TOTAL);

  /* the CPU clock again: a sleeping nested phase burns nothing */
  timing_fine_clock(0);
  timing_reset();
  timing_start(PH_MATRICES);
  timing_start(PH_MAT_GATHER);
  test_sleep(0.05);
  timing_stop(PH_MAT_GATHER);
  timing_stop(PH_MATRICES);
  g = timing_cpu(PH_MAT_GATHER);
  if (g > 0.01) FAIL("exact: a sleeping nested phase reports CPU %.4f, want ~0", g);
  return 0;
}

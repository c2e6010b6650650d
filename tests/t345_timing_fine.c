/* t345_timing_fine: the fine clock (timing_fine_clock(1): one thread per rank on a core of its
 * own). The nested phases and the waits run on the wall clock, the Table 2 rows and Total on
 * the CPU clock with the waits carved out at the rank's CPU rate k (its CPU over its wall
 * time in Total: 1 where the premise holds). Each scenario is a run of its own (reset, Total):
 *   1. spinning only (k = 1): a nested phase reports its wall time as CPU, a spinning wait
 *      inside it is carved out of it and of its row, as with the CPU clock (t341);
 *   2. a nested phase that sleeps, in a run that otherwise spins (k = 0.8): it reports k of
 *      its wall time (the fine clock's approximation), and 0 on the CPU clock
 *      (timing_fine_clock(0), the default);
 *   3. waits that sleep, as for a rank descheduled by a foreign load (k = 2/3): row A spins
 *      and waits, row B only spins; the rows still add up to Total (carving A's whole wait
 *      would leave A with 0 of its 0.05 s of work, charging the waits in proportion to each
 *      row's own rate would make the rows 12 % more than Total), and no row is negative.
 * Tolerances are wide: wall clocks on a loaded machine run ahead of the CPU clock. */
#include "timing_test.h"

int main(void)
{
  timing_reset();
  if (timing_fine_clock_wall()) FAIL("the fine clock is on by default");
  timing_fine_clock(1);
  if (!timing_fine_clock_wall()) FAIL("timing_fine_clock(1) did not switch it on");

  /* 1. spinning only */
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
  timing_stop(PH_TOTAL);
  double halo = timing_cpu(PH_GMRES_HALO), gm = timing_cpu(PH_GMRES);
  if (halo < 0.035 || halo > 0.04 + 0.05) FAIL("fine: halo CPU %.4f, want ~0.04 (wall, the wait carved out)", halo);
  if (gm < 0.05 || gm > 0.06 + 0.06) FAIL("fine: GMRES CPU %.4f, want ~0.06", gm);
  if (timing_wall(PH_GMRES_HALO) < 0.139) FAIL("fine: halo wall %.4f lost the wait", timing_wall(PH_GMRES_HALO));

  /* 2. a nested phase that sleeps 0.05 s in a run that spins 0.2 s: k ~ 0.8 */
  timing_reset();
  timing_start(PH_TOTAL);
  timing_start(PH_MATRICES);
  timing_start(PH_MAT_GATHER);
  test_sleep(0.05);
  timing_stop(PH_MAT_GATHER);
  timing_stop(PH_MATRICES);
  timing_start(PH_GMRES);
  test_spin_cpu(0.2);
  timing_stop(PH_GMRES);
  timing_stop(PH_TOTAL);
  double g = timing_cpu(PH_MAT_GATHER), m = timing_cpu(PH_MATRICES);
  if (g < 0.025 || g > 0.05) FAIL("fine: a sleeping nested phase reports CPU %.4f, want ~0.04 (0.8 of its wall time)", g);
  if (m > 0.02) FAIL("fine: the row above it reports CPU %.4f, want ~0 (the CPU clock)", m);

  /* 3. rows whose waits sleep: A spins 0.05 and waits 0.05, B spins 0.05; k ~ 2/3 */
  timing_reset();
  timing_start(PH_TOTAL);
  timing_start(PH_CONVERGENCE);
  test_spin_cpu(0.05);
  timing_wait_begin();
  test_sleep(0.05);
  timing_wait_end();
  timing_stop(PH_CONVERGENCE);
  timing_start(PH_NEWMARK);
  test_spin_cpu(0.05);
  timing_stop(PH_NEWMARK);
  timing_stop(PH_TOTAL);
  double a = timing_cpu(PH_CONVERGENCE), b = timing_cpu(PH_NEWMARK), tot = timing_cpu(PH_TOTAL);
  if (a < 0) FAIL("fine: a row whose wait slept reports negative CPU %.4f", a);
  if (a < 0.005) FAIL("fine: a row whose wait slept reports CPU %.4f, want ~0.017 (its spin less k of its wait)", a);
  if (b < 0.045) FAIL("fine: a row without waits reports CPU %.4f, want its spin 0.05", b);
  if (fabs(a + b - tot) > 0.05 * tot) FAIL("fine: rows %.4f + %.4f = %.4f, Total %.4f: not within 5 %%", a, b, a + b, tot);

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

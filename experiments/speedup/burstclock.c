/* burstclock.c: a preload library for parasol's SMPI runs (experiments/speedup/smpi.sh,
 * BURST_CLOCK=wall, the default). SimGrid times each compute burst between two MPI calls with
 * a thread CPU-time clock, and a CPU-clock read is a system call: ~1.5 us on this project's
 * VM, against ~27 ns for CLOCK_MONOTONIC through the vDSO. Part of each read lands inside the
 * burst it measures, so every MPI call charges ~1.5 us of simulated busy time to its rank: at
 * P = 8 on G12 half the simulated GMRES time, and most of the busy time of the rank with the
 * most messages (docs/EXPERIMENTS.md §10b). The simulated ranks run one at a time in one host
 * thread, so on a host that is not running other work the thread's CPU time and the elapsed
 * time advance together: this library answers the CPU-time clocks with CLOCK_MONOTONIC.
 * Load it with LD_PRELOAD for smpirun only (never for a real run: parasol's own timing would
 * then count waits as busy). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <time.h>

typedef int (*clock_gettime_fn)(clockid_t, struct timespec *);

int clock_gettime(clockid_t id, struct timespec *ts)
{
  static clock_gettime_fn next;
  if (!next) next = (clock_gettime_fn)dlsym(RTLD_NEXT, "clock_gettime");
  if (id == CLOCK_THREAD_CPUTIME_ID || id == CLOCK_PROCESS_CPUTIME_ID) id = CLOCK_MONOTONIC;
  return next ? next(id, ts) : -1;
}

/* timing.c: per-phase wall and CPU time, call counts, counters and the end-of-run report.
 *
 * What is measured. Each phase accumulates wall time (CLOCK_MONOTONIC) and process CPU time
 * (CLOCK_PROCESS_CPUTIME_ID: every thread of the rank, so a phase running 4 busy threads
 * for 1 s of wall shows 4 CPU s) and counts its calls. A phase started again while it is
 * already running (recursion, or a caller and a callee both timing it) is timed once, by
 * its outermost start.
 *
 * Waits. comm.c and the reduction wrappers bracket every MPI wait with timing_wait_begin/
 * end. The CPU burnt inside (Open MPI spins; oversubscribed ranks burn a core each) adds to
 * one running total W, and a phase charges itself (CPU at stop - CPU at start) - (W at stop
 * - W at start). So the carving applies to every phase on the stack at once, at two clock
 * reads per wait. Wall time is not carved: waiting is part of elapsed time.
 *
 * The fine clock. A CPU-clock read (CLOCK_PROCESS_CPUTIME_ID) is a system call, ~1.5 us on
 * this project's VM against ~27 ns for CLOCK_MONOTONIC through the vDSO, and the GMRES
 * sub-phases and the waits inside them take ~20 reads per GMRES iteration: ~1.5M reads, a
 * tenth of the study's airbag run. Where a rank runs one thread on a core of its own (no
 * oversubscription: run.c decides, timing_fine_clock), its CPU time and its elapsed time
 * advance together outside system calls, so the sub-phases (the indented rows) and the MPI
 * waits are timed on the wall clock; the Table 2 rows and Total keep the CPU clock (one read
 * per call: now_phase), with the waits carved out at the rank's CPU rate over Total
 * (snapshot, cpu_rate). PARASOL_TIMING_CPU=exact keeps the CPU clock everywhere. The
 * report's header says which.
 *
 * Total. The driver times PH_TOTAL itself, from start to end, independently of the rows;
 * the rows summing to Total is then a check the report prints (sum of Table 2 rows as % of
 * Total). Without a PH_TOTAL start, Total is the time since timing_reset.
 *
 * Report. timing_report is collective: MPI_Reduce of min/max/sum per phase and counter,
 * MPI_Gather of a few per-rank numbers (element-phase CPU, thread imbalance, predicted
 * share). Counters that every rank counts alike (steps, Newton, GMRES iterations,
 * cut-backs, AMG set-ups) are reported as their max over ranks; messages, bytes and element
 * evaluations are per-rank work and are summed.
 *
 * Call from the master thread only (MPI_THREAD_FUNNELED); calls from other threads are
 * ignored.
 */
#include "timing.h"
#include "kernel.h"

#include <errno.h>
#include <math.h>
#include <mpi.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>
#include "error.h"

#define TIMING_STACK 64
#define TIMING_MAX_THREADS 1024
#define TIMING_RANK_ROWS 64     /* per-rank rows printed in full up to this many ranks */

typedef struct {
  double wall, cpu;        /* accumulated, outermost calls only; cpu with the waits in it */
  double wait;             /* the waits inside, accumulated (CPU clock, or wall on the fine clock) */
  long long calls;
  int depth;               /* > 0 while running */
  double wall0, cpu0, wait0;
} phase_rec;

static phase_rec ph[PH_COUNT];
static phase_id stack[TIMING_STACK];
static int sp, overflow;              /* overflow: starts not pushed (stack full) */
static double counters[CNT_COUNT];
static double wait_cpu, wait_cpu0;
static int wait_depth;
static int fine_wall;                 /* timing_fine_clock: sub-phases and waits on the wall clock */
static double reset_wall, reset_cpu, reset_wait;
static time_t reset_date;             /* calendar time of timing_reset: the JSON's "date" */
static int initialized, warned;
static double thr_cpu[TIMING_MAX_THREADS];
static int thr_n;

static const char *const names[PH_COUNT] = {
  [PH_SETUP] = "FE model setup",
  [PH_COMM_SETUP] = "Communication setup",
  [PH_NEWMARK] = "Newmark operation",
  [PH_MATRICES] = "Matrices generation and assemblage",
  [PH_GMRES] = "GMRES solver",
  [PH_CONVERGENCE] = "Convergence check",
  [PH_IO] = "Input/output",
  [PH_INIT_ACCEL] = "Initial acceleration calculation",
  [PH_TOTAL] = "Total",
  [PH_MAT_MEMBRANE] = "membrane kernels",
  [PH_MAT_CABLE] = "cable kernels",
  [PH_MAT_PAYLOAD] = "payload and mass terms",
  [PH_MAT_LOADS] = "loads (pressure, drag, gravity)",
  [PH_MAT_GATHER] = "node gather and globalize",
  [PH_MAT_ASSEMBLE] = "assembly (local blocks, AMG CSR)",
  [PH_GMRES_MATVEC] = "operator products (K_eff x)",
  [PH_GMRES_HALO] = "halo exchange",
  [PH_GMRES_REDUCE] = "Allreduce of dots and norms",
  [PH_GMRES_PRECOND] = "preconditioner apply",
  [PH_GMRES_AMG_SETUP] = "AMG set-up",
  [PH_GMRES_COARSE_SETUP] = "coarse space set-up",
};

_Static_assert(TIMING_NTYPES == ELEM_NTYPES, "timing.h: TIMING_NTYPES is the number of element types");
static const char *const type_names[ELEM_NTYPES] = { "M3D3", "M3D4", "M3D9", "M3D6", "M3D8", "T3D2", "MASS" };

const char *timing_phase_name(phase_id p)
{
  return p >= 0 && p < PH_COUNT ? names[p] : "unknown phase";
}

phase_id timing_phase_parent(phase_id p)
{
  if (p >= PH_MAT_MEMBRANE && p <= PH_MAT_ASSEMBLE) return PH_MATRICES;
  if (p >= PH_GMRES_MATVEC && p <= PH_GMRES_COARSE_SETUP) return PH_GMRES;
  return PH_COUNT;
}

#ifdef PARASOL_SMPI
/* SimGrid SMPI (make smpi): every simulated rank is a context of one host process, so the
 * host's clocks mean nothing per rank. Both clocks are the simulated one (MPI_Wtime ends
 * the compute burst in progress, which SMPI times on the host and charges to the simulated
 * host, and returns the simulated time): "CPU" is simulated time with the MPI waits carved
 * out, the rank's busy time; "wall" is simulated elapsed time. Before MPI_Init and after
 * MPI_Finalize there is no simulated clock: 0. */
static double now_sim(void)
{
  int up = 0, down = 0;
  MPI_Initialized(&up);
  if (up) MPI_Finalized(&down);
  return up && !down ? MPI_Wtime() : 0.0;
}
static double now_wall(void) { return now_sim(); }
static double now_cpu(void) { return now_sim(); }
/* one read for both: every MPI_Wtime is a simcall (the burst before it is charged), and
 * halving them halves the host time the simulator spends on the timing module */
static void now_both(double *cpu, double *wall) { *cpu = *wall = now_sim(); }
#else
static double now_wall(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double now_cpu(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
static void now_both(double *cpu, double *wall) { *cpu = now_cpu(); *wall = now_wall(); }
#endif

/* the clock of the sub-phases and waits: the wall clock under timing_fine_clock(1) */
static double now_fine(void) { return fine_wall ? now_wall() : now_cpu(); }

/* W now, including a wait in progress; cpu is a CPU-clock read of now, used for the part in
 * progress unless the waits run on the wall clock */
static double wait_now(double cpu)
{
  if (!wait_depth) return wait_cpu;
  return wait_cpu + (fine_wall ? now_wall() : cpu) - wait_cpu0;
}

/* A phase's two clocks. A sub-phase under timing_fine_clock(1) reads the wall clock once.
 * A Table 2 row's stop reads the CPU clock, then the wall clock, and keeps the pair; its
 * start reads the wall clock first, then, under the fine clock and within CHAIN_S of the
 * last pair, takes its CPU start from that pair plus the wall time since (the fine clock's
 * premise: one thread, a core of its own, CPU and wall advance together), else it reads the
 * CPU clock. A CPU-clock read (a system call) at both ends of every row would leave one such
 * call per row call between the rows: ~2.5 % of Total on the 12 x 12 airbag's 3 ms
 * increments. A gap longer than CHAIN_S (set-up, or a rank descheduled between two rows)
 * reads the CPU clock. */
#define CHAIN_S 1e-4
static double last_cpu, last_wall;
static int last_ok;
static void now_phase(phase_id p, double *cpu, double *wall, int start)
{
  if (fine_wall && timing_phase_parent(p) != PH_COUNT) { *cpu = *wall = now_wall(); return; }
#ifndef PARASOL_SMPI
  if (start) {
    *wall = now_wall();
    if (fine_wall && last_ok && *wall - last_wall < CHAIN_S) *cpu = last_cpu + (*wall - last_wall);
    else *cpu = now_cpu();
    return;
  }
#else
  (void)start;   /* one simulated clock for both */
#endif
  now_both(cpu, wall);
  last_cpu = *cpu; last_wall = *wall; last_ok = 1;
}

void timing_fine_clock(int wall) { fine_wall = wall != 0; }
int timing_fine_clock_wall(void) { return fine_wall; }

static int muted;
void timing_mute(int on) { muted = on; }
static int off_master(void) { return muted || (omp_in_parallel() && omp_get_thread_num() != 0); }

void timing_reset(void)
{
  memset(ph, 0, sizeof ph);
  memset(counters, 0, sizeof counters);
  memset(thr_cpu, 0, sizeof thr_cpu);
  sp = overflow = thr_n = wait_depth = warned = 0;
  wait_cpu = wait_cpu0 = 0;
  reset_wall = now_wall();
  reset_cpu = now_cpu();
  reset_wait = 0;
  reset_date = time(NULL);
  last_ok = 0;
  initialized = 1;
}

static void ensure_init(void)
{
  if (!initialized) timing_reset();
}

static int valid(phase_id p) { return p >= 0 && p < PH_COUNT; }

void timing_start(phase_id p)
{
  if (!valid(p) || off_master()) return;
  ensure_init();
  phase_rec *r = &ph[p];
  if (r->depth++ == 0) {
    now_phase(p, &r->cpu0, &r->wall0, 1);
    r->wait0 = wait_now(r->cpu0);
  }
  if (sp < TIMING_STACK) stack[sp++] = p;
  else overflow++;
}

static void record_stop(phase_id p)
{
  phase_rec *r = &ph[p];
  if (r->depth <= 0) return;
  if (--r->depth == 0) {
    double cpu, wall;
    now_phase(p, &cpu, &wall, 0);
    r->cpu += cpu - r->cpu0;
    r->wall += wall - r->wall0;
    r->wait += wait_now(cpu) - r->wait0;
    r->calls++;
  }
}

void timing_stop(phase_id p)
{
  if (!valid(p) || off_master()) return;
  ensure_init();
  if (overflow > 0) { overflow--; record_stop(p); return; }
  int k = sp - 1;
  while (k >= 0 && stack[k] != p) k--;
  if (k < 0) {
    if (!warned++) fprintf(stderr, "parasol: timing: stop of '%s', which is not running (ignored)\n", names[p]);
    return;
  }
  if (k != sp - 1 && !warned++)
    fprintf(stderr, "parasol: timing: stop of '%s' while '%s' is innermost (closing both)\n",
            names[p], names[stack[sp - 1]]);
  while (sp > k) record_stop(stack[--sp]);
}

void timing_wait_begin(void)
{
  if (off_master()) return;
  if (wait_depth++ == 0) wait_cpu0 = now_fine();
}

void timing_wait_end(void)
{
  if (off_master() || wait_depth <= 0) return;
  if (--wait_depth == 0) wait_cpu += now_fine() - wait_cpu0;
}

void timing_count(count_id c, double n)
{
  if (c >= 0 && c < CNT_COUNT && !off_master()) counters[c] += n;
}

void timing_count_max(count_id c, double n)
{
  if (c >= 0 && c < CNT_COUNT && !off_master() && n > counters[c]) counters[c] = n;
}

double timing_counter(count_id c) { return c >= 0 && c < CNT_COUNT ? counters[c] : 0.0; }

/* accumulated time of p plus the part of a call still running, the waits not carved out;
 * Total falls back to the time since reset when it was never started */
static void raw_snapshot(phase_id p, double *cpu, double *wall, double *wait, long long *calls)
{
  ensure_init();
  const phase_rec *r = &ph[p];
  double c, w;
  now_phase(p, &c, &w, 0);
  *cpu = r->cpu;
  *wall = r->wall;
  *wait = r->wait;
  *calls = r->calls;
  if (r->depth > 0) {
    *cpu += c - r->cpu0;
    *wall += w - r->wall0;
    *wait += wait_now(c) - r->wait0;
    if (*calls == 0) *calls = 1;
  } else if (p == PH_TOTAL && r->calls == 0) {
    *cpu = c - reset_cpu;
    *wall = w - reset_wall;
    *wait = wait_now(c) - reset_wait;
    *calls = 1;
  }
}

/* The rate at which the rank's CPU clock followed its wall clock over Total: 1 where the
 * fine clock's premise holds; less on a rank descheduled by a foreign load. On the CPU clock
 * (the waits measured in CPU time) 1. */
static double cpu_rate(void)
{
  if (!fine_wall) return 1.0;
  double c, w, wt;
  long long n;
  raw_snapshot(PH_TOTAL, &c, &w, &wt, &n);
  return w > 0 && c < w ? c / w : 1.0;
}

/* The CPU p is charged, the waits carved out. On the CPU clock: CPU less the waits' CPU. On
 * the fine clock the waits are wall time, and each takes k = cpu_rate() of its wall as CPU,
 * a sub-phase (timed on the wall clock) k of its wall outside them: where the premise holds
 * (k = 1) that is the wall time outside the waits; where a foreign load descheduled the rank
 * (k < 1), carving the waits' whole wall time would take the rows' CPU to 0 with the work
 * still there, and the same k for every phase keeps the rows adding up to Total. */
static void snapshot(phase_id p, double *cpu, double *wall, long long *calls)
{
  double c, wt;
  raw_snapshot(p, &c, wall, &wt, calls);
  const double k = cpu_rate();
  if (fine_wall && timing_phase_parent(p) != PH_COUNT) *cpu = k * fmax(0.0, c - wt);
  else *cpu = fmax(0.0, c - k * wt);
}

double timing_cpu(phase_id p)
{
  if (!valid(p)) return 0;
  double c, w;
  long long n;
  snapshot(p, &c, &w, &n);
  return c;
}

double timing_wall(phase_id p)
{
  if (!valid(p)) return 0;
  double c, w;
  long long n;
  snapshot(p, &c, &w, &n);
  return w;
}

double timing_wait_cpu(void) { return wait_now(now_cpu()); }

void timing_thread_cpu(int nthreads, const double *cpu)
{
  if (off_master() || !cpu || nthreads <= 0) return;
  if (nthreads > TIMING_MAX_THREADS) nthreads = TIMING_MAX_THREADS;
  for (int t = 0; t < nthreads; t++) thr_cpu[t] += cpu[t];
  if (nthreads > thr_n) thr_n = nthreads;
}

/* ---------------------------------------------------------------- report */

/* per-rank numbers reduced over ranks */
enum { V_CPU = 0, V_WALL = PH_COUNT, V_CALLS = 2 * PH_COUNT, V_WAIT = 3 * PH_COUNT, V_N };
/* per-rank numbers gathered on rank 0 */
enum { G_MAT, G_GMRES, G_TOTAL, G_WAIT, G_THR_IMB, G_PRED, G_RSS, G_N };

/* the run record's layout version: 2 added schema_version and the record keys (commit, date,
 * host, command line, MPI library, peak memory, load); the figures of version 1 are unchanged */
#define TIMING_SCHEMA_VERSION 2
#ifdef PARASOL_COMMIT
#define TIMING_COMMIT PARASOL_COMMIT
#else
#define TIMING_COMMIT "unknown"
#endif
#define TIMING_HOST_MAX 256

static const char *const count_json[CNT_COUNT] = {
  "steps", "newton_iterations", "gmres_iterations", "messages", "bytes", "cutbacks",
  "amg_setups", "elem_evals", "gmres_max_per_newton", "coarse_setups", "damped_solves", "kept_solves",
  "matrix_passes", "rejected_increments", "cg_breakdowns"
};
static const char *const count_text[CNT_COUNT] = {
  "steps", "Newton iterations", "GMRES iterations", "messages", "bytes", "cut-backs",
  "AMG set-ups", "element evaluations", "most GMRES iterations in one Newton iteration",
  "coarse space set-ups", "damped Newton solves",
  "Newton solves with kept matrices", "element passes with matrices",
  "increments rejected for accuracy", "CG solves broken down (solved again by GMRES)"
};
static int count_summed(int c) { return c == CNT_MESSAGES || c == CNT_BYTES || c == CNT_ELEM_EVALS; }

typedef struct {
  int size;
  double vmin[V_N], vmax[V_N], vsum[V_N];
  double cnt[CNT_COUNT];
  double *g;               /* size x G_N, rank 0 only */
  char *hosts;             /* size x TIMING_HOST_MAX host names, rank 0 only */
} reduced;

/* this process's peak resident set in bytes (getrusage: Linux gives ru_maxrss in KiB) */
static double peak_rss_bytes(void)
{
  struct rusage ru;
  if (getrusage(RUSAGE_SELF, &ru) != 0) return -1;
  return 1024.0 * (double)ru.ru_maxrss;
}

/* min, avg, max over ranks of gathered per-rank value G_k */
static void gathered_stats(const reduced *R, int k, double *mn, double *avg, double *mx)
{
  *mn = *mx = R->g[k];
  double sum = 0;
  for (int r = 0; r < R->size; r++) {
    double v = R->g[r * G_N + k];
    sum += v;
    if (v < *mn) *mn = v;
    if (v > *mx) *mx = v;
  }
  *avg = sum / R->size;
}

/* the report order: each Table 2 row followed by its nested phases, Total last */
static int tree_order(phase_id *order)
{
  int k = 0;
  for (int top = 0; top < PH_TOTAL; top++) {
    order[k++] = (phase_id)top;
    for (int p = PH_TOTAL + 1; p < PH_COUNT; p++)
      if (timing_phase_parent((phase_id)p) == (phase_id)top) order[k++] = (phase_id)p;
  }
  order[k++] = PH_TOTAL;
  return k;
}

static double thread_imbalance(void)
{
  if (thr_n <= 0) return -1;
  double mx = 0, sum = 0;
  for (int t = 0; t < thr_n; t++) { sum += thr_cpu[t]; if (thr_cpu[t] > mx) mx = thr_cpu[t]; }
  return sum > 0 ? mx / (sum / thr_n) : -1;
}

/* the table's opening lines: what CPU and wall mean (simulated under SMPI), the column heads */
static void print_table_head(FILE *out, const timing_info *info, int P)
{
  int threads = info && info->threads > 0 ? info->threads : 1;
#ifdef PARASOL_SMPI
  fprintf(out, "\nTiming: %d rank%s x %d thread%s, SIMULATED by SimGrid SMPI: every time below is "
          "simulated seconds (MPI_Wtime), not host time.\nCPU = simulated seconds of the rank with "
          "its MPI waits carved out (compute and sends); wall = simulated elapsed seconds.\n"
          "min/avg/max over ranks; imbal = CPU max/avg; %%Total = CPU avg / Total CPU avg.\n",
          P, P == 1 ? "" : "s", threads, threads == 1 ? "" : "s");
#else
  fprintf(out, "\nTiming: %d rank%s x %d thread%s. CPU = process CPU seconds summed over all "
          "threads of a rank, MPI waits carved out; wall = elapsed seconds.\n",
          P, P == 1 ? "" : "s", threads, threads == 1 ? "" : "s");
  if (fine_wall)
    fprintf(out, "One thread per rank on a core of its own: the indented rows and the MPI waits are timed on the\n"
            "wall clock (PARASOL_TIMING_CPU=exact: on the CPU clock, ~1.5 us a read).\n");
  fprintf(out, "min/avg/max over ranks; imbal = CPU max/avg; %%Total = CPU avg / Total CPU avg.\n");
#endif
  fprintf(out, "%-38s %9s %10s %10s %10s %6s %6s %10s %10s %10s\n", "phase", "calls", "CPU min",
          "CPU avg", "CPU max", "imbal", "%Total", "wall min", "wall avg", "wall max");
}

/* one row per phase in tree order (nested phases that never ran left out) */
static void print_phase_rows(FILE *out, const reduced *R, double tot_cpu)
{
  const int P = R->size;
  phase_id order[PH_COUNT];
  int n = tree_order(order);
  for (int k = 0; k < n; k++) {
    phase_id p = order[k];
    int nested = timing_phase_parent(p) != PH_COUNT;
    if (nested && R->vmax[V_CALLS + p] == 0) continue;   /* nested and never run: omit */
    double avg = R->vsum[V_CPU + p] / P;
    char label[64];
    snprintf(label, sizeof label, "%s%s", nested ? "  " : "", names[p]);
    fprintf(out, "%-38s %9.0f %10.4f %10.4f %10.4f %6.2f %6.1f %10.4f %10.4f %10.4f\n", label,
            R->vmax[V_CALLS + p], R->vmin[V_CPU + p], avg, R->vmax[V_CPU + p],
            avg > 0 ? R->vmax[V_CPU + p] / avg : 1.0, tot_cpu > 0 ? 100 * avg / tot_cpu : 0.0,
            R->vmin[V_WALL + p], R->vsum[V_WALL + p] / P, R->vmax[V_WALL + p]);
  }
}

/* the lines under the rows: the rows' sum against Total, MPI waits, memory, counts */
static void print_table_totals(FILE *out, const reduced *R, double tot_cpu, double tot_wall)
{
  const int P = R->size;
  double rows_cpu = 0, rows_wall = 0;
  for (int p = 0; p < PH_TOTAL; p++) { rows_cpu += R->vsum[V_CPU + p] / P; rows_wall += R->vsum[V_WALL + p] / P; }
  fprintf(out, "GMRES solver time outside its sub-phases is the Krylov method's vector updates and\n"
               "dots (CG or GMRES), with GMRES also Gram-Schmidt and the small least-squares problem\n"
               "(cg.c and gmres.c stay free of timing calls).\n");
  fprintf(out, "Table 2 rows sum to %.1f%% of Total CPU and %.1f%% of Total wall (avg over ranks).\n",
          tot_cpu > 0 ? 100 * rows_cpu / tot_cpu : 0.0, tot_wall > 0 ? 100 * rows_wall / tot_wall : 0.0);
  fprintf(out, "CPU inside MPI waits (carved out above): min %.4f avg %.4f max %.4f s\n",
          R->vmin[V_WAIT], R->vsum[V_WAIT] / P, R->vmax[V_WAIT]);
  double rmn, ravg, rmx;
  gathered_stats(R, G_RSS, &rmn, &ravg, &rmx);
  if (rmn >= 0)
    fprintf(out, "Peak resident memory per rank (getrusage): min %.1f avg %.1f max %.1f MiB\n",
            rmn / 1048576, ravg / 1048576, rmx / 1048576);
  fprintf(out, "Counts:");
  for (int c = 0; c < CNT_COUNT; c++)
    fprintf(out, "%s %s %.0f", c ? "," : "", count_text[c], R->cnt[c]);
  fprintf(out, " (messages, bytes, element evaluations summed over ranks)\n");
  if (R->cnt[CNT_NEWTON] > 0)
    fprintf(out, "GMRES iterations per Newton iteration: mean %.1f, max %.0f\n",
            R->cnt[CNT_GMRES] / R->cnt[CNT_NEWTON], R->cnt[CNT_GMRES_MAX]);
}

/* one rank's row: its CPU times, thread imbalance, measured and predicted share (g: its G_N values) */
static void print_rank_row(FILE *out, int r, const double *g, int have_thr, int have_pred, double mat_sum)
{
  fprintf(out, "                  %5d %10.4f %10.4f %10.4f %10.4f", r, g[G_MAT], g[G_GMRES],
          g[G_TOTAL], g[G_WAIT]);
  if (have_thr) {
    if (g[G_THR_IMB] >= 0) fprintf(out, " %9.3f", g[G_THR_IMB]);
    else fprintf(out, " %9s", "-");
  }
  if (have_pred) {
    double meas = mat_sum > 0 ? g[G_MAT] / mat_sum : 0;
    fprintf(out, " %8.2f%%", 100 * meas);
    if (g[G_PRED] > 0) {
      double err = 100 * (meas - g[G_PRED]) / g[G_PRED];
      fprintf(out, " %8.2f%% %+7.1f%%", 100 * g[G_PRED], err);
    } else if (g[G_PRED] == 0) {
      fprintf(out, " %8.2f%% %8s", 0.0, "-");
    } else {
      fprintf(out, " %9s %8s", "-", "-");
    }
  }
  fputc('\n', out);
}

/* per rank: element phase, thread imbalance, measured vs predicted share */
static void print_per_rank(FILE *out, const reduced *R)
{
  const int P = R->size;
  double mat_sum = 0;
  int have_thr = 0, have_pred = 0;
  for (int r = 0; r < P; r++) {
    mat_sum += R->g[r * G_N + G_MAT];
    have_thr |= R->g[r * G_N + G_THR_IMB] >= 0;
    have_pred |= R->g[r * G_N + G_PRED] >= 0;
  }
  if (P == 1 && !have_thr && !have_pred) return;
  fprintf(out, "Per rank (CPU s):  rank %10s %10s %10s %10s", "Matrices", "GMRES", "Total", "MPI wait");
  if (have_thr) fprintf(out, " %9s", "thr imbal");
  if (have_pred) fprintf(out, " %9s %9s %8s", "measured", "predicted", "error");
  fputc('\n', out);
  /* many ranks: show rank 0 and the ranks with the least and the most element CPU */
  double worst = 0;
  int rmin = 0, rmax = 0;
  for (int r = 0; r < P; r++) {
    const double *g = R->g + r * G_N;
    if (g[G_MAT] < R->g[rmin * G_N + G_MAT]) rmin = r;
    if (g[G_MAT] > R->g[rmax * G_N + G_MAT]) rmax = r;
    if (g[G_PRED] > 0 && mat_sum > 0) {
      double err = 100 * (g[G_MAT] / mat_sum - g[G_PRED]) / g[G_PRED];
      if (fabs(err) > worst) worst = fabs(err);
    }
  }
  for (int r = 0; r < P; r++) {
    if (P > TIMING_RANK_ROWS && r != 0 && r != rmin && r != rmax) continue;
    print_rank_row(out, r, R->g + r * G_N, have_thr, have_pred, mat_sum);
  }
  if (P > TIMING_RANK_ROWS)
    fprintf(out, "(%d ranks: rank 0 and the ranks with the least and most Matrices CPU shown; all in the JSON)\n", P);
  if (have_thr) fprintf(out, "thr imbal = max/avg of per-thread CPU in the element phase.\n");
  if (have_pred)
    fprintf(out, "measured = rank's share of Matrices CPU; predicted = balance cost model; worst |error| %.1f%%\n", worst);
}

static void print_table(FILE *out, const timing_info *info, const reduced *R)
{
  const int P = R->size;
  const double tot_cpu = R->vsum[V_CPU + PH_TOTAL] / P, tot_wall = R->vsum[V_WALL + PH_TOTAL] / P;
  print_table_head(out, info, P);
  print_phase_rows(out, R, tot_cpu);
  print_table_totals(out, R, tot_cpu, tot_wall);
  print_per_rank(out, R);
}

static void json_str(FILE *f, const char *s)
{
  if (!s) { fputs("null", f); return; }
  fputc('"', f);
  for (const unsigned char *c = (const unsigned char *)s; *c; c++) {
    if (*c == '"' || *c == '\\') fprintf(f, "\\%c", *c);
    else if (*c < 0x20) fprintf(f, "\\u%04x", *c);
    else fputc(*c, f);
  }
  fputc('"', f);
}

static void json_num(FILE *f, double x)
{
  if (isfinite(x)) fprintf(f, "%.12g", x);
  else fputs("null", f);
}

/* this process's command line as a JSON array of its arguments (Linux /proc/self/cmdline:
 * the arguments NUL-separated), null where it cannot be read */
static void json_cmdline(FILE *f)
{
  FILE *c = fopen("/proc/self/cmdline", "rb");
  static char buf[65536];
  size_t n = c ? fread(buf, 1, sizeof buf - 1, c) : 0;
  if (c) fclose(c);
  if (n == 0) { fputs("null", f); return; }
  buf[n] = '\0';
  fputc('[', f);
  for (size_t k = 0; k < n; k += strlen(buf + k) + 1) {
    if (k) fputs(", ", f);
    json_str(f, buf + k);
  }
  fputc(']', f);
}

/* distinct host names among the ranks' (rank 0's gathered list) */
static int count_hosts(const reduced *R)
{
  int nhost = 0;
  for (int r = 0; r < R->size; r++) {
    int seen = 0;
    for (int q = 0; q < r && !seen; q++)
      seen = !strcmp(R->hosts + (size_t)r * TIMING_HOST_MAX, R->hosts + (size_t)q * TIMING_HOST_MAX);
    nhost += !seen;
  }
  return nhost;
}

/* "mpi": the library's version string (trailing newlines and blanks cut) and the standard */
static void json_mpi(FILE *f)
{
  char lib[MPI_MAX_LIBRARY_VERSION_STRING + 1] = "";
  int liblen = 0, vmaj = 0, vmin = 0;
  MPI_Get_library_version(lib, &liblen);
  lib[liblen < 0 ? 0 : liblen > MPI_MAX_LIBRARY_VERSION_STRING ? MPI_MAX_LIBRARY_VERSION_STRING : liblen] = '\0';
  for (size_t k = strlen(lib); k > 0 && (lib[k - 1] == '\n' || lib[k - 1] == ' ' || lib[k - 1] == '\0'); k--) lib[k - 1] = '\0';
  MPI_Get_version(&vmaj, &vmin);
  fputs(",\n  \"mpi\": {\"library\": ", f);
  json_str(f, lib);
  fprintf(f, ", \"standard\": \"%d.%d\"}", vmaj, vmin);
}

/* the run record: schema, version, commit, date, hosts, command line, MPI, memory, load, cores */
static void json_record(FILE *f, const reduced *R)
{
  fprintf(f, "{\n  \"schema_version\": %d,\n  \"parasol\": ", TIMING_SCHEMA_VERSION);
  json_str(f, PARASOL_VERSION);
  fputs(",\n  \"commit\": ", f);
  json_str(f, TIMING_COMMIT);
  char date[32] = "";
  struct tm tmu;
  if (gmtime_r(&reset_date, &tmu)) strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tmu);
  fputs(",\n  \"date\": ", f);
  json_str(f, date[0] ? date : NULL);
  fputs(",\n  \"host\": ", f);
  json_str(f, R->hosts[0] ? R->hosts : NULL);
  fprintf(f, ",\n  \"hosts\": %d,\n  \"command_line\": ", count_hosts(R));
  json_cmdline(f);
  json_mpi(f);
  double rmn, ravg, rmx;
  gathered_stats(R, G_RSS, &rmn, &ravg, &rmx);
  fputs(",\n  \"peak_rss_bytes\": {\"min\": ", f);
  json_num(f, rmn);
  fputs(", \"avg\": ", f);
  json_num(f, ravg);
  fputs(", \"max\": ", f);
  json_num(f, rmx);
  double load[3];
  fputs("},\n  \"load_average\": ", f);
  if (getloadavg(load, 3) == 3) fprintf(f, "[%.2f, %.2f, %.2f]", load[0], load[1], load[2]);
  else fputs("null", f);
  fprintf(f, ",\n  \"cores\": %ld", sysconf(_SC_NPROCESSORS_ONLN));
#ifdef PARASOL_SMPI
  fputs(",\n  \"clock\": \"simulated (SimGrid SMPI): every time is simulated seconds; cpu = with the MPI waits carved out\"", f);
#else
  fputs(fine_wall ? ",\n  \"clock\": \"cpu: process CPU time for the Table 2 rows and Total, the sub-phases and the MPI "
                    "waits on the wall clock (one thread per rank on a core of its own)\""
                  : ",\n  \"clock\": \"cpu: process CPU time, MPI waits carved out\"", f);
#endif
}

/* the run's parameters: ranks, threads, binding, strategy, solver choices, deck, model, dt, steps */
static void json_params(FILE *f, const timing_info *info, const reduced *R)
{
  fputs(",\n  \"phase_calls\": ", f);
  json_str(f, "completed outermost start-stop pairs of the phase (a start while it runs is not a call), "
              "max over ranks");
  fprintf(f, ",\n  \"ranks\": %d,\n  \"threads\": %d,\n  \"bind\": %s,\n  \"strategy\": ",
          R->size, info && info->threads > 0 ? info->threads : 1,
          info && info->bind ? "true" : "false");
  json_str(f, info ? info->strategy : NULL);
  for (int k = 0; info && k < info->nsolver && k < TIMING_MAX_SOLVER; k++) {
    fputs(",\n  ", f);
    json_str(f, info->solver[k].key);
    fputs(": ", f);
    json_str(f, info->solver[k].value);
  }
  fputs(",\n  \"deck\": ", f);
  json_str(f, info ? info->deck : NULL);
  fprintf(f, ",\n  \"model\": {\"nodes\": %lld, \"elements\": %lld, \"equations\": %lld",
          info ? info->nodes : 0, info ? info->elements : 0, info ? info->equations : 0);
  for (int t = 0; t < ELEM_NTYPES; t++) fprintf(f, ", \"%s\": %lld", type_names[t], info ? info->elems_by_type[t] : 0);
  fputs("},\n  \"dt\": ", f);
  json_num(f, info ? info->dt : 0);
  fprintf(f, ",\n  \"steps\": %lld", info ? info->steps : (long long)R->cnt[CNT_STEPS]);
}

/* "phases": calls, CPU and wall min/avg/max and the parent of each phase */
static void json_phases(FILE *f, const reduced *R)
{
  const int P = R->size;
  fputs(",\n  \"phases\": [\n", f);
  /* Table 2 rows in study order, then nested phases, Total last */
  phase_id order[PH_COUNT];
  int n = 0;
  for (int p = 0; p < PH_TOTAL; p++) order[n++] = (phase_id)p;
  for (int p = PH_TOTAL + 1; p < PH_COUNT; p++) order[n++] = (phase_id)p;
  order[n++] = PH_TOTAL;
  for (int k = 0; k < n; k++) {
    phase_id p = order[k], par = timing_phase_parent(p);
    fputs("    {\"name\": ", f);
    json_str(f, names[p]);
    fprintf(f, ", \"calls\": %.0f", R->vmax[V_CALLS + p]);
    const char *key[6] = { "cpu_min", "cpu_avg", "cpu_max", "wall_min", "wall_avg", "wall_max" };
    double val[6] = { R->vmin[V_CPU + p], R->vsum[V_CPU + p] / P, R->vmax[V_CPU + p],
                      R->vmin[V_WALL + p], R->vsum[V_WALL + p] / P, R->vmax[V_WALL + p] };
    for (int i = 0; i < 6; i++) { fprintf(f, ", \"%s\": ", key[i]); json_num(f, val[i]); }
    fputs(", \"parent\": ", f);
    json_str(f, par == PH_COUNT ? NULL : names[par]);
    fprintf(f, "}%s\n", k + 1 < n ? "," : "");
  }
  fputs("  ]", f);
}

/* "counts": the counters (summed or max over ranks) and GMRES iterations per Newton iteration */
static void json_counts(FILE *f, const reduced *R)
{
  fputs(",\n  \"counts\": {", f);
  for (int c = 0; c < CNT_COUNT; c++) {
    fprintf(f, "%s\"%s\": ", c ? ", " : "", count_json[c]);
    json_num(f, R->cnt[c]);
  }
  fputs(", \"gmres_per_newton_mean\": ", f);
  json_num(f, R->cnt[CNT_NEWTON] > 0 ? R->cnt[CNT_GMRES] / R->cnt[CNT_NEWTON] : 0.0);
  fputs("}", f);
}

/* "per_rank": each rank's CPU times, thread imbalance, measured and predicted share, memory */
static void json_per_rank(FILE *f, const reduced *R)
{
  const int P = R->size;
  fputs(",\n  \"per_rank\": [", f);
  double mat_sum = 0;
  for (int r = 0; r < P; r++) mat_sum += R->g[r * G_N + G_MAT];
  for (int r = 0; r < P; r++) {
    const double *g = R->g + r * G_N;
    fprintf(f, "%s\n    {\"rank\": %d, \"matrices_cpu\": ", r ? "," : "", r);
    json_num(f, g[G_MAT]);
    fputs(", \"gmres_cpu\": ", f); json_num(f, g[G_GMRES]);
    fputs(", \"total_cpu\": ", f); json_num(f, g[G_TOTAL]);
    fputs(", \"wait_cpu\": ", f); json_num(f, g[G_WAIT]);
    fputs(", \"thread_imbalance\": ", f);
    if (g[G_THR_IMB] >= 0) json_num(f, g[G_THR_IMB]); else fputs("null", f);
    fputs(", \"measured_share\": ", f); json_num(f, mat_sum > 0 ? g[G_MAT] / mat_sum : 0);
    fputs(", \"predicted_share\": ", f);
    if (g[G_PRED] >= 0) json_num(f, g[G_PRED]); else fputs("null", f);
    fputs(", \"peak_rss_bytes\": ", f);
    if (g[G_RSS] >= 0) json_num(f, g[G_RSS]); else fputs("null", f);
    fputc('}', f);
  }
  fputs("\n  ]", f);
}

static int write_json(const char *path, const timing_info *info, const reduced *R)
{
  FILE *f = fopen(path, "w");
  if (!f) return ps_error(PS_EINPUT, "cannot write timing JSON '%s': %s", path, strerror(errno));
  json_record(f, R);
  json_params(f, info, R);
  json_phases(f, R);
  json_counts(f, R);
  json_per_rank(f, R);
  fputs("\n}\n", f);
  int bad = ferror(f);
  if (fclose(f) || bad) return ps_error(PS_EINPUT, "cannot write timing JSON '%s': write failed", path);
  return PS_OK;
}

int timing_report(const timing_info *info, FILE *out, const char *json_path)
{
  int mpi_up = 0, mpi_down = 0, rank = 0;
  MPI_Initialized(&mpi_up);
  if (mpi_up) MPI_Finalized(&mpi_down);
  const int use_mpi = mpi_up && !mpi_down;
  reduced R;
  memset(&R, 0, sizeof R);
  R.size = 1;
  if (use_mpi) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &R.size);
  }

  double v[V_N], g[G_N];
  for (int p = 0; p < PH_COUNT; p++) {
    long long calls;
    snapshot((phase_id)p, &v[V_CPU + p], &v[V_WALL + p], &calls);
    v[V_CALLS + p] = (double)calls;
  }
  v[V_WAIT] = timing_wait_cpu();
  for (int i = V_WAIT + 1; i < V_N; i++) v[i] = 0;
  g[G_MAT] = v[V_CPU + PH_MATRICES];
  g[G_GMRES] = v[V_CPU + PH_GMRES];
  g[G_TOTAL] = v[V_CPU + PH_TOTAL];
  g[G_WAIT] = v[V_WAIT];
  g[G_THR_IMB] = thread_imbalance();
  g[G_PRED] = info ? info->predicted_share : -1;
  g[G_RSS] = peak_rss_bytes();
  double cmax[CNT_COUNT], csum[CNT_COUNT];
  char host[TIMING_HOST_MAX] = "";
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  host[sizeof host - 1] = '\0';

  if (rank == 0) {
    R.g = ps_malloc(sizeof(double) * (size_t)R.size * G_N);
    R.hosts = ps_calloc((size_t)R.size, TIMING_HOST_MAX);
  }
  if (use_mpi) {
    MPI_Reduce(v, R.vmin, V_N, MPI_DOUBLE, MPI_MIN, 0, MPI_COMM_WORLD);
    MPI_Reduce(v, R.vmax, V_N, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    MPI_Reduce(v, R.vsum, V_N, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    MPI_Reduce(counters, cmax, CNT_COUNT, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    MPI_Reduce(counters, csum, CNT_COUNT, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    MPI_Gather(g, G_N, MPI_DOUBLE, R.g, G_N, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    MPI_Gather(host, TIMING_HOST_MAX, MPI_CHAR, R.hosts, TIMING_HOST_MAX, MPI_CHAR, 0, MPI_COMM_WORLD);
  } else {
    memcpy(R.vmin, v, sizeof v);
    memcpy(R.vmax, v, sizeof v);
    memcpy(R.vsum, v, sizeof v);
    memcpy(cmax, counters, sizeof cmax);
    memcpy(csum, counters, sizeof csum);
    memcpy(R.g, g, sizeof g);
    memcpy(R.hosts, host, sizeof host);
  }

  int rc = PS_OK;
  char msg[512] = "";
  if (rank == 0) {
    for (int c = 0; c < CNT_COUNT; c++) R.cnt[c] = count_summed(c) ? csum[c] : cmax[c];
    if (out) { print_table(out, info, &R); fflush(out); }
    if (json_path) {
      rc = write_json(json_path, info, &R);
      if (rc) snprintf(msg, sizeof msg, "%s", ps_errmsg());
    }
    free(R.g);
    free(R.hosts);
  }
  if (use_mpi) {   /* every rank returns rank 0's verdict, with its message */
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (rc) {
      MPI_Bcast(msg, (int)sizeof msg, MPI_CHAR, 0, MPI_COMM_WORLD);
      if (rank) ps_error(rc, "%s", msg);
    }
  }
  return rc;
}

const char *timing_eta_text(char *buf, double elapsed, double frac)
{
  /* frac > 0 and finite first: a denormal fraction's estimate overflows to inf */
  const double left = frac > 0 && frac <= 1 && isfinite(elapsed) && elapsed >= 0 ? elapsed * ((1 - frac) / frac) : NAN;
  if (!(left >= 0) || !(left <= 1e4 * 86400.0)) snprintf(buf, 32, "--");
  else if (left < 1e4) snprintf(buf, 32, "%.0fs", left);
  else if (left < 48 * 3600.0) snprintf(buf, 32, "%.1fh", left / 3600.0);
  else snprintf(buf, 32, "%.1fd", left / 86400.0);
  return buf;
}

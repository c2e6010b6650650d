/* timing.h: per-phase wall and CPU time, call counts and event counters (DESIGN §7).
 *
 * Phases nest: the study's Table 2 rows are the top level; finer phases nest under one
 * parent and print indented. timing_start/timing_stop keep a stack; CPU time is process
 * CPU time (all threads). Time spent inside MPI waits is carved out of the CPU time of
 * every phase on the stack (timing_wait_begin/end, called by comm.c and the reduction
 * wrappers), so oversubscribed ranks that spin in MPI still report honest compute.
 */
#ifndef PARASOL_TIMING_H
#define PARASOL_TIMING_H

#include <stdio.h>
#include "types.h"

/* element types counted in the record: ELEM_NTYPES of kernels/kernel.h (timing.c checks) */
#define TIMING_NTYPES 7

typedef enum {
  /* Table 2 rows, in the study's order */
  PH_SETUP = 0,        /* FE model setup: read, partition, distribute, build blocks */
  PH_COMM_SETUP,       /* Communication setup: trace construction and checks */
  PH_NEWMARK,          /* Newmark operation: predictor, kinematic updates (system mode) */
  PH_MATRICES,         /* Matrices generation and assemblage */
  PH_GMRES,            /* GMRES solver */
  PH_CONVERGENCE,      /* Convergence check */
  PH_IO,               /* Input/output */
  PH_INIT_ACCEL,       /* Initial acceleration calculation */
  PH_TOTAL,            /* Total */
  /* nested phases */
  PH_MAT_MEMBRANE,     /* under MATRICES: membrane kernels */
  PH_MAT_CABLE,        /* under MATRICES: cable kernels */
  PH_MAT_PAYLOAD,      /* under MATRICES: payload / mass terms */
  PH_MAT_LOADS,        /* under MATRICES: pressure, drag, gravity */
  PH_MAT_GATHER,       /* under MATRICES: node gather + globalize of F_eff */
  PH_MAT_ASSEMBLE,     /* under MATRICES: local block matrix (product assembled) and AMG CSR assembly */
  PH_GMRES_MATVEC,     /* under GMRES: K_eff x, element by element or assembled */
  PH_GMRES_HALO,       /* under GMRES: localize/globalize */
  PH_GMRES_REDUCE,     /* under GMRES: Allreduce of dots and norms */
  PH_GMRES_PRECOND,    /* under GMRES: preconditioner apply */
  PH_GMRES_AMG_SETUP,  /* under GMRES: AMG hierarchy set-up */
  PH_GMRES_COARSE_SETUP, /* under GMRES: two-level coarse space set-up (basis, A_c, LU) */
  PH_COUNT
} phase_id;

typedef enum {
  CNT_STEPS = 0, CNT_NEWTON, CNT_GMRES, CNT_MESSAGES, CNT_BYTES, CNT_CUTBACKS,
  CNT_AMG_SETUPS, CNT_ELEM_EVALS,
  CNT_GMRES_MAX,       /* most GMRES iterations of one Newton solve (a maximum, not a sum) */
  CNT_COARSE_SETUPS,   /* two-level coarse space set-ups */
  CNT_DAMPED,          /* Newton solves with the Levenberg-Marquardt inertia weight (GLOBALIZATION=LM) */
  CNT_KEPT,            /* Newton solves with the element matrices of an earlier iterate (TANGENT=KEPT, AUTO) */
  CNT_MATRIX_PASSES,   /* element passes that computed the element matrices (the others: forces only) */
  CNT_REJECTED,        /* automatic increments redone because the local error estimate exceeded ERROR TOL */
  CNT_CG_BREAKDOWNS,   /* CG solves that broke down (p^T A p <= 0) and were solved again by GMRES */
  CNT_COUNT
} count_id;

const char *timing_phase_name(phase_id p);   /* "FE model setup", ... */
phase_id timing_phase_parent(phase_id p);    /* PH_COUNT for top-level phases */

void timing_reset(void);
/* on = 1: every start, stop, wait and count is ignored until timing_mute(0)
 * (the SMPI build's untimed warm pass, ebe.c) */
void timing_mute(int on);
void timing_start(phase_id p);
void timing_stop(phase_id p);                /* must match the innermost started phase */
void timing_wait_begin(void);                /* entering an MPI wait (not compute) */
void timing_wait_end(void);
/* wall != 0: the sub-phases and the MPI waits are timed on the wall clock (a rank of one thread
 * on a core of its own; timing.c says why); 0: the CPU clock everywhere (the default) */
void timing_fine_clock(int wall);
int timing_fine_clock_wall(void);
void timing_count(count_id c, double n);
void timing_count_max(count_id c, double n);   /* counter = max(counter, n) */
double timing_counter(count_id c);
double timing_cpu(phase_id p);               /* this rank's CPU seconds so far */
double timing_wall(phase_id p);
double timing_wait_cpu(void);                /* this rank's CPU seconds inside MPI waits so far
                                                (carved out of every phase on the stack) */

/* The progress line's estimate of the time left, elapsed seconds for a fraction frac done,
 * into buf (>= 32 chars), returned: "42s" below 10^4 s, "3.5h" below 48 h, "12.0d" up to
 * 10^4 days, "--" when it cannot be told (nothing done yet, a fraction outside (0, 1], a
 * non-finite or larger estimate), never "infs" or "nans". */
const char *timing_eta_text(char *buf, double elapsed, double frac);

/* Per-thread CPU seconds in the element phase, recorded by the element loops. */
void timing_thread_cpu(int nthreads, const double *cpu);

/* One "key": "value" of the JSON (a *SOLVER choice: run.c fills them from solver_choices) */
typedef struct { const char *key, *value; } timing_kv;
#define TIMING_MAX_SOLVER 8

/* Run parameters printed with the report and written into the JSON. */
typedef struct {
  int ranks, threads, bind;
  const char *strategy, *deck;
  long long nodes, elements, equations;
  long long elems_by_type[TIMING_NTYPES];
  double dt; long long steps;
  /* predicted element-cost share of this rank (0..1), for measured-vs-predicted; <0: none */
  double predicted_share;
  /* the solver choices in force, in order, each under its key ("precond": "bjacobi", ...;
   * a NULL value is written as null) */
  int nsolver;
  timing_kv solver[TIMING_MAX_SOLVER];
} timing_info;

/* Total: the driver times every top-level section (Table 2 rows) and PH_TOTAL from start
 * to end independently, so the rows adding up to Total is a check, printed in the report.
 * If PH_TOTAL was never started, Total is the time since timing_reset. Phases still
 * running at report time count up to now.
 * Collective over MPI_COMM_WORLD: reduce min/avg/max over ranks; rank 0 prints the table
 * to out (NULL: don't print) and writes JSON to json_path (NULL: don't). Returns 0 or an
 * error (unwritable JSON file). */
int timing_report(const timing_info *info, FILE *out, const char *json_path);

#endif

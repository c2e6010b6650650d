/* solver.h: one parasol run on one rank's part — steps, HHT-alpha / static Newton
 * increments, element-by-element GMRES, outputs. Implemented in driver.c, with newton.c,
 * operator.c, residual.c and energy.c (their shared state: run_ctx.h). */
#ifndef PARASOL_SOLVER_H
#define PARASOL_SOLVER_H

#include <mpi.h>
#include "model.h"
#include "decomp.h"

typedef struct {
  const char *outdir;       /* --out (default "out") */
  int quiet;                /* --quiet: no header, no progress, no table */
  int progress;             /* per-step progress line (rank 0, a terminal) */
  int precond;              /* --precond: PRECOND_* or PRECOND_DEFAULT (deck decides) */
  int checkpoint_every;     /* --checkpoint-every N (0: none) */
  const char *restart;      /* --restart FILE */
  int max_cutbacks;         /* halvings of one increment before giving up (10) */
  int forcing;              /* --forcing: FORCING_* or FORCING_DEFAULT (deck decides) */
  int product;              /* --product: PRODUCT_* or PRODUCT_DEFAULT (deck, then product_resolve) */
  int tangent;              /* --tangent: TANGENT_* or TANGENT_DEFAULT (deck decides) */
  int mass;                 /* --mass: MASS_* or MASS_DEFAULT (deck decides) */
  int krylov;               /* --krylov: KRYLOV_* or KRYLOV_DEFAULT (deck, then krylov_resolve) */
} solver_opts_run;

typedef struct {
  long long increments, newton, gmres, cutbacks;
  double final_residual;    /* relative residual of the last converged increment */
  double elem_evals;        /* element evaluations (for the figure of merit) */
  int failed_step;          /* deck step index of a numerical failure, -1 none */
  char reason[1536];        /* the failure: the step, time, reason, cut-backs and the checkpoint path (up to 1200) */
} solver_summary;

/* The solver options step s runs with: the deck's (model_solver_opts) under the command
 * line's --precond, --forcing, --product, --tangent, --mass and --krylov, the product and the Krylov
 * method resolved (product_resolve, krylov_resolve) and,
 * when --precond changed the preconditioner and no deck gives MAX GMRES, that
 * preconditioner's default cap. */
solver_opts solver_step_opts(const model *m, int s, const solver_opts_run *o);

/* Run every step of m on this rank's part d (collective). Returns PS_OK, PS_EINPUT (an
 * output could not be written) or PS_ENUMERIC (a step failed after all cut-backs; the
 * last converged state has been written). */
int solver_run(MPI_Comm comm, const model *m, decomp *d, const solver_opts_run *o,
               solver_summary *sum);

#endif

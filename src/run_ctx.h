/* run_ctx.h: the state of one run shared by the solver's files (driver.c, newton.c,
 * operator.c, residual.c, energy.c), and the functions they call in one another. Private
 * to these files: the rest of the code sees solver.h. */
#ifndef PARASOL_RUN_CTX_H
#define PARASOL_RUN_CTX_H

#include "solver.h"
#include "amg.h"
#include "coarse.h"
#include "csvlog.h"
#include "ebe.h"
#include "enclosure.h"
#include "error.h"
#include "hht.h"
#include "history.h"
#include "lbsr.h"
#include "precond.h"


typedef struct {
  MPI_Comm comm;
  const model *m;
  decomp *d;
  ebe_ctx *e;
  comm_trace *t;
  const solver_opts_run *o;
  int rank;
  lidx n, nl;                  /* system dofs 3*nown, element-mode dofs 3*nloc */
  real *M, *C;                 /* per system dof: lumped mass, damping mass */
  int consistent;              /* this step: MASS=CONSISTENT in a dynamic step (ebe_set_mass) */
  real *zl, *ml;               /* consistent mass: (a, b) 6 per local node; its product, 3 per node */
  real mass_ca;                /* the coefficient the element matrices were built with */
  real *u0, *v0, *a0, *u1, *v1, *a1;  /* element mode */
  real *F, *xl, *yl;           /* element mode work */
  real *G, *du, *Q0, *Pn, *Dg, *gwork;  /* system mode */
  real *sum_b, *sum_x, *sum_Dg;  /* element mode: GMRES's right-hand side and solution, Dg (op_sum_mode) */
  unsigned char *sum_fixed;      /* element mode: the fixed flags */
  real *sum9;                    /* 9 per local node: op_sum_localize's exchange */
  ebe_precond pc;              /* jacobi / bjacobi (element by element) */
  unsigned char *fixed;        /* system dofs: Dirichlet */
  real *fixval;
  int ngrav; real **Gv; int *gamp;
  gidx ncl; lidx *cl_dof; real *cl_val; int *cl_amp;
  solver_opts so;
  amg *amg;                    /* assembled K_eff + BoomerAMG (precond amg), NULL otherwise */
  coarse *cs;                  /* coarse space (precond twolevel), NULL otherwise */
  lbsr *lb;                    /* the element matrices summed per rank (product assembled), NULL if no step uses it */
  int cs_stale;                /* the coarse space must be rebuilt before the next solve */
  int cs_ref_its;              /* GMRES iterations of the first solve after its last set-up (-1: none yet) */
  int cs_every, cs_mult;       /* PARASOL_COARSE_REBUILD=every; PARASOL_COARSE_CYCLE=mult */
  real *pw;                    /* system-mode scratch of the multiplicative two-level cycle */
  int inject_rank; long long inject_inc;  /* test hook inject-inverted=rank:increment (env.h) */
  long long inc_global;        /* increments completed in the run */
  int trace_newton;            /* PARASOL_TRACE_NEWTON set: one line per Newton iteration */
  int last_its;                /* GMRES iterations of the last solve (max_it if capped), -1 before the first:
                                * the amg and twolevel reuse rules read it */
  real eta_prev, res_prev;     /* Eisenstat-Walker state within one increment */
  real lm_mu;                  /* Levenberg-Marquardt weight on the inertia diagonal (GLOBALIZATION=LM) */
  int kept_ok;                 /* the stored element matrices, assembled blocks and preconditioner are those
                                * of a solve of this increment or of the last accepted one (TANGENT=KEPT, AUTO may
                                * solve with them); 0 after a cut-back, a new step or a checkpoint */
  real disp_floor;             /* smallest displacement scale of the correction test (below) */
  real model_size;             /* reference bounding-box diagonal (absurd states, HHT_ABSURD) */
  enclosure encl;              /* the closed pressure-loaded surfaces (absurd states, HHT_INSIDE_OUT) */
  real *absurd_red;            /* absurd()'s reduction: the mean displacement, then the volumes */
  char absurd_why[128];        /* why the last absurd state was absurd */
  real corr_tol;               /* automatic dynamic increments: NEWTON_CORRECTION_FRACTION x ERROR TOL
                                * (the correction test's floor); 0 otherwise */
  int precond_auto;            /* the step's block Jacobi is the default: may fall back to AMG */
  int fell_back;               /* it did (until the step's end or the next checkpoint) */
  int step_of_so;              /* the step rc->so belongs to */
  /* current increment's coefficients */
  hht_params hp;
  real alpha, cv;
  int dynamic;
  /* output */
  history hist;
  int frame, nframe_cap; real *frame_times;
  int *cell_type; lidx *cell_ptr, *cell_conn; gidx *cell_id;
  lidx ncell;
  /* counters */
  long long gmres_its_inc;
  real *gmres_work; size_t gmres_work_n;
  int newton_its_inc;
  real last_res;
  real *rf;                    /* reaction forces at the accepted state (system mode; NULL: no RF print) */
  csvlog *inc_log;             /* rank 0: OUT/increments.csv, one row per attempted increment */
  csvlog *energy_log;          /* rank 0: OUT/energy.csv, one row per accepted increment */
  real *en_R, *en_P, *en_D;    /* energy balance: internal, applied and damping forces of the
                                * last accepted state (system mode) */
  real *en_Pe;                 /* element-mode scratch: the element loads */
  real *en_Fel;                /* element-mode scratch: the elastic element forces (BETA damping on) */
  int rate;                    /* this step is dynamic and some rank's section has BETA damping */
  real en_ke0, en_wint, en_wext, en_wdamp;  /* the step's start kinetic energy and the works so far */
} run_ctx;

static inline real *vec(lidx n) { return ps_calloc((size_t)n + 1, sizeof(real)); }

/* What became of one increment's Newton solve (the driver's inc_reason names them). */
enum { INC_OK = 0, INC_NEWTON = 1, INC_ELEMENT = 2, INC_NONFINITE = 3, INC_LINEAR = 4, INC_ERROR = 5,
       INC_ABSURD = 6 };

/* ---------- operator.c: system-mode vector helpers, the GMRES operators ---------- */

real dot_local(const real *x, const real *y, lidx n);
/* Global 2-norm of a system-mode vector. Collective. */
real norm2(run_ctx *rc, const real *x);
/* K_eff applied element by element (gmres_op callbacks; ctx is the run_ctx). */
void op_apply(void *ctx, const real *x, real *y);
void op_precond(void *ctx, const real *x, real *y);
void op_precond_amg(void *ctx, const real *x, real *y);
void op_precond_twolevel(void *ctx, const real *x, real *y);
void op_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out);
/* The consistent mass (M_lumped + dM) and its lumped-diagonal preconditioner. */
void op_mass(void *ctx, const real *x, real *y);
void op_mass_precond(void *ctx, const real *x, real *y);
real *gmres_workspace(run_ctx *rc, lidx n, int restart);
/* GMRES in element mode (docs/SOLVER.md "One exchange per product"): vectors at every local
 * node, the ghosts' entries equal to their owners' (the same operations on the same values),
 * dots over the owned dofs (op_dots), K_eff x finished by one interface sum (comm_sum) where
 * op_apply localizes x and globalizes y: the same bits at the owned dofs, half the exchanges.
 * op_sum_mode: whether a solve runs so (more than one rank, jacobi or bjacobi, PARASOL_EXCHANGE
 * not "two"). op_sum_localize: sum_b, sum_Dg and sum_fixed at every local node from b, Dg and
 * fixed at the owned ones (one localize). */
int op_sum_mode(const run_ctx *rc);
void op_sum_localize(run_ctx *rc, const real *b);
void op_apply_sum(void *ctx, const real *x, real *y);
void op_precond_sum(void *ctx, const real *x, real *y);
void mass_product(run_ctx *rc, real *z, real *y);

/* ---------- residual.c: loads, kinematics, the residual ---------- */

void nodal_loads(run_ctx *rc, real t, real ramp, real *P);
void kinematics(run_ctx *rc);
int residual(run_ctx *rc, int want_K);
/* The set-up of absurd() (the closed surfaces, the whole model's: every rank the same), and its end. */
void absurd_setup(run_ctx *rc);
void absurd_free(run_ctx *rc);
int absurd(run_ctx *rc);
void initial_acceleration(run_ctx *rc, real t, real ramp);

/* ---------- newton.c: the step's preconditioner, one increment's Newton solve ---------- */

void precond_select(run_ctx *rc, int s);
/* Newton for the increment to t1 (load ramp ramp for statics): INC_OK or why not. */
int newton(run_ctx *rc, real t1, real ramp);

/* ---------- energy.c: the energy balance, the reaction forces ---------- */

void energy_start(run_ctx *rc);
void energy_accept(run_ctx *rc, real t);
void reaction_forces(run_ctx *rc);

#endif

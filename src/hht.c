/* hht.c: the time loop — HHT-alpha dynamic increments, static increments, Newton,
 * cut-back, outputs.
 *
 * Dynamic (HHT-alpha, alpha in [-1/3, 0], beta = (1-alpha)^2/4, gamma = (1-2alpha)/2):
 *   G(u1) = M a1 + (1+alpha) C v1 - alpha C v0 + (1+alpha) Q(u1, v1) - alpha Q0 = 0
 *   Q(u, v) = R(u) - P(u, v, t)  (internal minus external; pressure follows the surface,
 *   drag depends on v), Q0 = Q at the start of the increment,
 *   a1 = (u1 - u0 - dt v0) / (beta dt^2) - (1/(2 beta) - 1) a0,
 *   v1 = v0 + dt [(1 - gamma) a0 + gamma a1].
 *   With da1/du1 = 1/(beta dt^2) and dv1/du1 = gamma/(beta dt) the Newton matrix is
 *   K_eff = M/(beta dt^2) + (1+alpha) gamma/(beta dt) (C + C_drag) + (1+alpha) (K + K_load)
 *   (the study's Eq. 8 prints the damping term over dt^2; consistent linearization gives dt).
 *   Predictor (PREDICTOR=): Newmark's, u1 = u0 + dt v0 + (1/2 - beta) dt^2 a0 (the default),
 *   or the study's Taylor step u1 = u0 + dt v0 + dt^2/2 a0 (hht_predict).
 * Static: G(u) = R(u) - lambda P(u) with lambda = t/T for loads without an amplitude.
 * M and C = d M are lumped by default (diagonal, per node: the nodal part added in the
 * matrix-vector product); MASS=CONSISTENT puts the consistent mass's off-diagonal part
 * dM into the element matrices. Element matrices hold the rest. */
#include "solver.h"
#include "ebe.h"
#include "env.h"
#include "fsutil.h"
#include "amg.h"
#include "precond.h"
#include "coarse.h"
#include "lbsr.h"
#include "checkpoint.h"
#include "csvlog.h"
#include "error.h"
#include "gmres.h"
#include "hht.h"
#include "history.h"
#include "timing.h"
#include "vec.h"
#include "vtk.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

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
                                * of a solve of this increment or of the last accepted one (TANGENT=KEPT may
                                * solve with them); 0 after a cut-back, a new step or a checkpoint */
  real disp_floor;             /* smallest displacement scale of the correction test (below) */
  real model_size;             /* reference bounding-box diagonal (absurd states, HHT_ABSURD) */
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

static real *vec(lidx n) { return ps_calloc((size_t)n + 1, sizeof(real)); }

/* ---------- HHT algebra (hht.h) ---------- */

real hht_ew_forcing(int k, real rn, real rn_prev, real eta_prev, real floor, real rn_conv)
{
  real e = 0.1;
  if (k > 0) {
    real r = rn / rn_prev;
    e = 0.9 * r * r;
    real sg = 0.9 * eta_prev * eta_prev;
    if (sg > 0.1) e = fmax(e, sg);
  }
  real eta = fmin(0.1, fmax(e, floor));
  if (rn <= rn_conv) eta = fmax(eta, 0.5);
  return eta;
}

hht_params hht_params_make(real alpha, real dt)
{
  hht_params p;
  p.alpha = alpha; p.dt = dt;
  p.beta = 0.25 * (1 - alpha) * (1 - alpha);
  p.gamma = 0.5 * (1 - 2 * alpha);
  p.ca = 1.0 / (p.beta * dt * dt);
  p.cv = p.gamma / (p.beta * dt);
  return p;
}

void hht_predict(const hht_params *p, int newmark, lidx n, const real *u0, const real *v0,
                 const real *a0, const unsigned char *fixed, const real *fixval, real *u1)
{
  const real ca = (newmark ? 0.5 - p->beta : 0.5) * p->dt * p->dt;
  for (lidx i = 0; i < n; i++)
    u1[i] = fixed && fixed[i] ? fixval[i] : u0[i] + p->dt * v0[i] + ca * a0[i];
}

void hht_kinematics(const hht_params *p, lidx n, const real *u0, const real *v0, const real *a0,
                    const real *u1, real *v1, real *a1)
{
  const real b = p->beta, g = p->gamma, dt = p->dt;
  for (lidx i = 0; i < n; i++) {
    a1[i] = (u1[i] - u0[i] - dt * v0[i]) / (b * dt * dt) - (0.5 / b - 1.0) * a0[i];
    v1[i] = v0[i] + dt * ((1.0 - g) * a0[i] + g * a1[i]);
  }
}

void hht_residual(const hht_params *p, lidx n, const real *F, const real *P, const real *M,
                  const real *C, const real *a1, const real *v1, const real *v0, const real *Q0,
                  const unsigned char *fixed, real *G)
{
  const real w = 1.0 + p->alpha;
  for (lidx i = 0; i < n; i++) {
    real g = F[i] - w * P[i] + M[i] * a1[i] + w * C[i] * v1[i] - p->alpha * (C[i] * v0[i] + Q0[i]);
    G[i] = fixed && fixed[i] ? 0.0 : g;
  }
}

void hht_nodal_diagonal(const hht_params *p, lidx n, const real *M, const real *C, real *Dg)
{
  for (lidx i = 0; i < n; i++) Dg[i] = M[i] * p->ca + (1.0 + p->alpha) * p->cv * C[i];
}

real hht_local_error2(const hht_params *p, lidx n, const real *a0, const real *a1, const unsigned char *fixed)
{
  const real c = p->dt * p->dt * (p->beta - 1.0 / 6.0);
  real s = 0;
  for (lidx i = 0; i < n; i++) {
    if (fixed && fixed[i]) continue;
    const real e = c * (a1[i] - a0[i]);
    s += e * e;
  }
  return s;
}

real hht_dt_factor(real r, int newton_its, int max_iter, int target, int cut)
{
  real f = r > 0 ? 0.9 * pow(r, -1.0 / 3.0) : HHT_DT_GROW;
  f = fmin(HHT_DT_GROW, fmax(HHT_DT_SHRINK, f));
  if (cut || 2 * newton_its > max_iter) f = fmin(f, 1.0);
  if (target > 0 && newton_its > target) f = fmin(f, fmax(HHT_DT_SHRINK, (real)target / newton_its));
  return f;
}

/* ---------- system-mode vector helpers (owned dofs, global reductions) ---------- */

static real dot_local(const real *x, const real *y, lidx n) { return vec_dot_blocked(n, x, y); }

static real norm2(run_ctx *rc, const real *x)
{
  real s = dot_local(x, x, rc->n);
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, &s, 1);
  timing_stop(PH_GMRES_REDUCE);
  return sqrt(s);
}

/* ---------- GMRES operator: K_eff applied element by element ---------- */

static void op_apply(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  lidx n = rc->n;
  real *xl = rc->xl, *yl = rc->yl;
  const real *Dg = rc->Dg;
  const unsigned char *fx = rc->fixed;
  /* simd: gcc -O2 keeps these selects scalar otherwise (they cost 2 % of the airbag) */
#pragma omp simd
  for (lidx i = 0; i < n; i++) xl[i] = fx[i] ? 0.0 : x[i];
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, rc->xl, 3);
  timing_stop(PH_GMRES_HALO);
  timing_start(PH_GMRES_MATVEC);
  if (rc->so.product == PRODUCT_ASSEMBLED) lbsr_apply(rc->lb, rc->xl, rc->yl);
  else ebe_apply(rc->e, rc->xl, rc->yl);
  timing_stop(PH_GMRES_MATVEC);
  timing_start(PH_GMRES_HALO);
  comm_globalize(rc->t, rc->yl, 3);
  timing_stop(PH_GMRES_HALO);
#pragma omp simd
  for (lidx i = 0; i < n; i++) y[i] = fx[i] ? x[i] : yl[i] + Dg[i] * x[i];
}

static void op_precond(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  ebe_precond_apply(&rc->pc, x, y);
  timing_stop(PH_GMRES_PRECOND);
}

static void op_precond_amg(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  amg_apply(rc->amg, x, y);
  timing_stop(PH_GMRES_PRECOND);
}

/* Two-level: block Jacobi plus the coarse correction (coarse.h). Additive (default):
 * y = Mb^-1 x + P Ac^-1 P^T x. Multiplicative (PARASOL_COARSE_CYCLE=mult): y = Mb^-1 x,
 * then y += P Ac^-1 P^T (x - A y), one more operator product per application. */
static void op_precond_twolevel(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  timing_start(PH_GMRES_PRECOND);
  ebe_precond_apply(&rc->pc, x, y);
  if (rc->cs_mult && rc->cs->ok) {
    timing_stop(PH_GMRES_PRECOND);
    op_apply(rc, y, rc->pw);
    timing_start(PH_GMRES_PRECOND);
    for (lidx i = 0; i < rc->n; i++) rc->pw[i] = x[i] - rc->pw[i];
    coarse_correct(rc->cs, rc->pw, y);
  } else {
    coarse_correct(rc->cs, x, y);
  }
  timing_stop(PH_GMRES_PRECOND);
}

static void op_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out)
{
  run_ctx *rc = ctx;
  vec_dots_blocked(rc->n, nd, x, y, out);
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, out, nd);
  timing_stop(PH_GMRES_REDUCE);
}

/* ---------- loads ---------- */

static void nodal_loads(run_ctx *rc, real t, real ramp, real *P)
{
  memset(P, 0, (size_t)rc->n * sizeof(real));
  for (int k = 0; k < rc->ngrav; k++) {
    real a = rc->gamp[k] >= 0 ? model_amplitude(rc->m, rc->gamp[k], t) : ramp;
    for (lidx i = 0; i < rc->n; i++) P[i] += a * rc->Gv[k][i];
  }
  for (gidx k = 0; k < rc->ncl; k++) {
    real a = rc->cl_amp[k] >= 0 ? model_amplitude(rc->m, rc->cl_amp[k], t) : ramp;
    P[rc->cl_dof[k]] += a * rc->cl_val[k];
  }
}

static void add_bcs(run_ctx *rc, const bc *b, gidx nb)
{
  for (gidx k = 0; k < nb; k++) {
    lidx l = decomp_local(rc->d, b[k].node);
    if (l < 0 || l >= rc->d->nown) continue;
    rc->fixed[3 * l + b[k].dof] = 1;
    rc->fixval[3 * l + b[k].dof] = b[k].value;
  }
}

solver_opts solver_step_opts(const model *m, int s, const solver_opts_run *o)
{
  solver_opts so = model_solver_opts(m, s);
  if (o->forcing != FORCING_DEFAULT) so.forcing = o->forcing;
  if (o->precond != PRECOND_DEFAULT && o->precond != so.precond) {
    so.precond = o->precond;
    const int step_cap = s >= 0 && s < m->nstep ? m->steps[s].solver.max_gmres : -1;
    if (step_cap < 0 && m->solver.max_gmres < 0)   /* the preconditioner's default */
      so.max_gmres = so.precond == PRECOND_AMG ? 200 : 2000;   /* jacobi, bjacobi, twolevel: 2000 */
  }
  if (o->product != PRODUCT_DEFAULT) so.product = o->product;
  if (o->tangent != TANGENT_DEFAULT) so.tangent = o->tangent;
  if (o->mass != MASS_DEFAULT) so.mass = o->mass;
  so.product = product_resolve(so.product, so.precond);
  return so;
}

static void element_pass_config(run_ctx *rc);

/* Step s's solver options; with the preconditioner not chosen (deck, CLI), block Jacobi may
 * give way to AMG for the rest of the step (precond_fallback). */
static void precond_select(run_ctx *rc, int s)
{
  const model *m = rc->m;
  rc->so = solver_step_opts(m, s, rc->o);
  rc->precond_auto = rc->so.precond == PRECOND_BJACOBI && rc->o->precond == PRECOND_DEFAULT &&
                     m->solver.precond == PRECOND_DEFAULT && m->steps[s].solver.precond == PRECOND_DEFAULT;
  rc->step_of_so = s;
  rc->fell_back = 0;
  element_pass_config(rc);
}

/* The default block Jacobi left GMRES at its cap: AMG from here to the end of the step (or
 * the next checkpoint, where the run goes back to block Jacobi as a restart from it would).
 * Collective (every rank saw the same GMRES result). */
static int precond_fallback(run_ctx *rc, real t)
{
  if (!rc->amg) {
    timing_start(PH_COMM_SETUP);
    int ae = amg_create(rc->comm, rc->d, &rc->amg);
    timing_stop(PH_COMM_SETUP);
    if (ae) return ae;
  }
  /* the step's options as if amg had been asked for (its GMRES cap unless the deck sets one) */
  const int cap = rc->so.max_gmres;
  solver_opts_run amg_o = *rc->o;
  amg_o.precond = PRECOND_AMG;
  rc->so = solver_step_opts(rc->m, rc->step_of_so, &amg_o);
  rc->precond_auto = 0;
  rc->fell_back = 1;
  rc->last_its = -1;
  rc->kept_ok = 0;
  element_pass_config(rc);
  if (rc->rank == 0 && !rc->o->quiet)
    fprintf(stderr, "parasol: note: at t=%.6g block Jacobi left GMRES at its cap of %d iterations: "
                    "AMG for the rest of the step (PRECONDITIONER=BJACOBI keeps block Jacobi)\n",
            t, cap);
  return PS_OK;
}

/* Set up everything that depends on step s: BCs, element loads, gravity, point loads. */
static void step_setup(run_ctx *rc, int s)
{
  const model *m = rc->m;
  const step *st = &m->steps[s];
  memset(rc->fixed, 0, (size_t)rc->n);
  memset(rc->fixval, 0, (size_t)rc->n * sizeof(real));
  add_bcs(rc, m->bcs, m->nbc);
  add_bcs(rc, st->bcs, st->nbc);
  ebe_set_step_loads(rc->e, m, s);
  for (int k = 0; k < rc->ngrav; k++) free(rc->Gv[k]);
  free(rc->Gv); free(rc->gamp);
  rc->ngrav = 0;
  rc->Gv = ps_calloc((size_t)st->ndload + 1, sizeof(real *));
  rc->gamp = ps_calloc((size_t)st->ndload + 1, sizeof(int));
  for (int k = 0; k < st->ndload; k++) {
    const dload *dl = &st->dloads[k];
    if (dl->kind != DLOAD_GRAV) continue;
    real *f = ps_calloc((size_t)rc->nl, sizeof(real));
    ebe_gravity(rc->e, &m->elsets[dl->elset], m->nelem, dl->value, dl->dir, f);
    comm_globalize(rc->t, f, 3);
    rc->Gv[rc->ngrav] = f;
    rc->gamp[rc->ngrav++] = dl->amp;
  }
  free(rc->cl_dof); free(rc->cl_val); free(rc->cl_amp);
  rc->cl_dof = ps_malloc((size_t)(st->ncload + 1) * sizeof(lidx));
  rc->cl_val = ps_malloc((size_t)(st->ncload + 1) * sizeof(real));
  rc->cl_amp = ps_malloc((size_t)(st->ncload + 1) * sizeof(int));
  rc->ncl = 0;
  for (gidx k = 0; k < st->ncload; k++) {
    lidx l = decomp_local(rc->d, st->cloads[k].node);
    if (l < 0 || l >= rc->d->nown) continue;
    rc->cl_dof[rc->ncl] = 3 * l + st->cloads[k].dof;
    rc->cl_val[rc->ncl] = st->cloads[k].value;
    rc->cl_amp[rc->ncl++] = st->cloads[k].amp;
  }
  precond_select(rc, s);
  rc->cs_stale = 1;   /* the fixed dofs may have changed: a new basis */
  rc->kept_ok = 0;    /* and the loads and matrices: no kept ones across a step boundary */
}

/* What the element pass stores for the preconditioner of rc->so (while K_e is in cache). */
static void element_pass_config(run_ctx *rc)
{
  ebe_set_capture(rc->e, rc->so.precond == PRECOND_BJACOBI || rc->so.precond == PRECOND_TWOLEVEL ? EBE_CAPTURE_BLOCKS
                         : rc->so.precond == PRECOND_JACOBI ? EBE_CAPTURE_DIAG : 0);
  /* the assembled product with a preconditioner that reads only the captured diagonals: with
   * one thread the element pass sums K_e into the local blocks itself (no stored K_e, no
   * second pass over them: the airbag's element phase and assembly 7.1 -> 6.7 s per rank,
   * the same bits; docs/SOLVER.md) */
  ebe_set_scatter(rc->e, rc->so.product == PRODUCT_ASSEMBLED && rc->lb &&
                                (rc->so.precond == PRECOND_BJACOBI || rc->so.precond == PRECOND_JACOBI) ? rc->lb : NULL);
}

/* ---------- one Newton solve for the increment t0 -> t0+dt ---------- */

enum { INC_OK = 0, INC_NEWTON = 1, INC_ELEMENT = 2, INC_NONFINITE = 3, INC_LINEAR = 4, INC_ERROR = 5,
       INC_ABSURD = 6 };
static const char *inc_reason[] = {"converged", "Newton did not converge", "an element inverted",
                                   "NaN or Inf in the residual", "the AMG preconditioner failed",
                                   "the local error estimate asks for an increment below the minimum",
                                   "nodes spread beyond " HHT_ABSURD_TEXT " times the model's size"};

/* kinematics of the iterate: a1, v1 from u1 (owned dofs) */
static void kinematics(run_ctx *rc)
{
  if (rc->dynamic) hht_kinematics(&rc->hp, rc->n, rc->u0, rc->v0, rc->a0, rc->u1, rc->v1, rc->a1);
}

static void op_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out);

/* GMRES's scratch for GMRES(restart) on the system dofs, grown on demand and kept */
static real *gmres_workspace(run_ctx *rc, int restart)
{
  size_t need = gmres_work_size(rc->n, restart);
  if (need > rc->gmres_work_n) {
    free(rc->gmres_work);
    rc->gmres_work = ps_malloc(need * sizeof(real));
    rc->gmres_work_n = need;
  }
  return rc->gmres_work;
}

/* y = sum_e dM_e (a_e + d b_e) from z = (a, b) at the owned nodes (6 per node; element mode
 * after the localize), y system mode in its first n values. Collective. */
static void mass_product(run_ctx *rc, real *z, real *y)
{
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, z, 6);
  timing_stop(PH_GMRES_HALO);
  ebe_mass_apply(rc->e, z, y);
  timing_start(PH_MAT_GATHER);
  comm_globalize(rc->t, y, 3);
  timing_stop(PH_MAT_GATHER);
}

/* Consistent mass operator for the initial acceleration: y = (M_lumped + dM) x, fixed and
 * massless dofs identity; preconditioned by the lumped diagonal. */
static void op_mass(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  for (lidx l = 0; 3 * l < rc->n; l++)
    for (int c = 0; c < 3; c++) {
      const lidx i = 3 * l + c;
      rc->zl[6 * l + c] = rc->fixed[i] || rc->M[i] <= 0 ? 0.0 : x[i];
      rc->zl[6 * l + 3 + c] = 0.0;
    }
  mass_product(rc, rc->zl, rc->ml);
  for (lidx i = 0; i < rc->n; i++)
    y[i] = rc->fixed[i] || rc->M[i] <= 0 ? x[i] : rc->M[i] * x[i] + rc->ml[i];
}

static void op_mass_precond(void *ctx, const real *x, real *y)
{
  run_ctx *rc = ctx;
  for (lidx i = 0; i < rc->n; i++) y[i] = rc->fixed[i] || rc->M[i] <= 0 ? x[i] : x[i] / rc->M[i];
}

/* Residual G at the iterate (system mode), element matrices if want_K. Collective. */
static int residual(run_ctx *rc, int want_K)
{
  const real w = rc->dynamic ? 1.0 + rc->alpha : 1.0;
  timing_start(PH_GMRES_HALO);
  comm_localize(rc->t, rc->u1, 3);
  if (rc->dynamic) comm_localize(rc->t, rc->v1, 3);
  timing_stop(PH_GMRES_HALO);
  int st = ebe_force_for_elems(rc->e, rc->u1, rc->v1, w, rc->dynamic ? rc->cv : 0.0, want_K, rc->F);
  /* fault injection for the collective-failure tests: this rank "meets an inverted
   * element" on the first attempt of one increment */
  if (rc->rank == rc->inject_rank && rc->inc_global + 1 == rc->inject_inc) {
    st = KERN_INVERTED;
    rc->inject_rank = -1;
  }
  timing_start(PH_MAT_GATHER);
  comm_globalize(rc->t, rc->F, 3);
  timing_stop(PH_MAT_GATHER);
  timing_count(CNT_ELEM_EVALS, rc->d->nelem);
  if (want_K) timing_count(CNT_MATRIX_PASSES, 1);
  if (rc->dynamic) {
    hht_residual(&rc->hp, rc->n, rc->F, rc->Pn, rc->M, rc->C, rc->a1, rc->v1, rc->v0, rc->Q0, rc->fixed, rc->G);
    if (rc->consistent) {   /* + dM a1 + dC ((1+alpha) v1 - alpha v0), dC = d dM per element */
      for (lidx l = 0; 3 * l < rc->n; l++)
        for (int c = 0; c < 3; c++) {
          const lidx i = 3 * l + c;
          rc->zl[6 * l + c] = rc->a1[i];
          rc->zl[6 * l + 3 + c] = w * rc->v1[i] - rc->alpha * rc->v0[i];
        }
      mass_product(rc, rc->zl, rc->ml);
      for (lidx i = 0; i < rc->n; i++) if (!rc->fixed[i]) rc->G[i] += rc->ml[i];
    }
  } else
    for (lidx i = 0; i < rc->n; i++) rc->G[i] = rc->fixed[i] ? 0.0 : rc->F[i] - rc->Pn[i];
  return comm_allreduce_int_max(rc->t, st);
}

/* A converged state whose nodes spread beyond HHT_ABSURD times the model's size (its
 * reference bounding-box diagonal) from their mean displacement is no answer: the increment
 * fails (cut back, then exit 2 with the reason) instead of being written out. The mean is
 * taken out so that a rigid translation (a payload falling far) stays an answer. Collective. */
static int absurd(run_ctx *rc)
{
  timing_start(PH_CONVERGENCE);
  real sum[4] = {0, 0, 0, (real)(rc->n / 3)}, umax = 0;
  for (lidx i = 0; i < rc->n; i++) sum[i % 3] += rc->u1[i];
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, sum, 4);
  timing_stop(PH_GMRES_REDUCE);
  for (lidx i = 0; i < rc->n; i++) umax = fmax(umax, fabs(rc->u1[i] - sum[i % 3] / fmax(sum[3], 1)));
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_max(rc->t, &umax, 1);
  timing_stop(PH_GMRES_REDUCE);
  timing_stop(PH_CONVERGENCE);
  return !(umax <= HHT_ABSURD * rc->model_size);
}

static int newton(run_ctx *rc, real t1, real ramp)
{
  const lidx n = rc->n;
  timing_start(PH_NEWMARK);
  ebe_set_time(rc->e, rc->m, t1, ramp);
  nodal_loads(rc, t1, ramp, rc->Pn);
  /* predictor */
  if (rc->dynamic)
    hht_predict(&rc->hp, rc->so.predictor == PREDICT_NEWMARK, n, rc->u0, rc->v0, rc->a0, rc->fixed,
                rc->fixval, rc->u1);
  else
    for (lidx i = 0; i < n; i++) rc->u1[i] = rc->fixed[i] ? rc->fixval[i] : rc->u0[i];
  kinematics(rc);
  timing_stop(PH_NEWMARK);
  real ref = 0, dun = 0, incn = 0;
  const real tol = rc->so.newton_tol;
  /* the correction test's tolerance: NEWTON TOL, or in an automatic dynamic increment the
   * looser of it and NEWTON_CORRECTION_FRACTION x ERROR TOL (rc->corr_tol, set per step) */
  const real ctol = fmax(tol, rc->corr_tol);
  /* TANGENT=KEPT: the last increment took one Newton solve (a settled structure, whose
   * predictor is likely within a few tolerances): the predictor's residual comes first,
   * alone, and the last matrices may solve for its correction (below) */
  const int keep = rc->so.tangent == TANGENT_KEPT;
  const int settled = keep && rc->kept_ok && rc->newton_its_inc == 1;
  rc->newton_its_inc = 0;
  rc->gmres_its_inc = 0;
  real prev_rel = HUGE_VAL, step_frac = 1.0;
  int lazy = 0, backtracks = 0, trial = 0, after_trial = 0, polished = 0;
  for (int k = 0;; k++) {
    /* Close to convergence (the last relative residual within 100 tol) the next
     * evaluation is likely the last: compute forces only, and the element matrices only
     * if another iteration is needed. */
    /* A halved step's trial, too, is evaluated forces only: most are rejected again, and the
     * one that is taken gets its matrices next (the same iterate, lazy == 2), so the matrices
     * are those of the same states as before, one matrix pass per halving saved. */
    if (lazy) lazy = 2;   /* after_trial stays: this pass may re-evaluate a taken trial with its matrices */
    else {
      const int near = (k > 0 && prev_rel <= 1e2 * tol) || (k == 0 && settled);
      lazy = trial || near;
      after_trial = trial && !near;
    }
    trial = 0;
    if (lazy != 1) rc->kept_ok = 0;   /* the stored matrices are about to change */
    timing_start(PH_MATRICES);
    int st = residual(rc, lazy != 1);
    timing_stop(PH_MATRICES);
    timing_start(PH_CONVERGENCE);
    if (st != KERN_OK) { timing_stop(PH_CONVERGENCE); return st == KERN_INVERTED ? INC_ELEMENT : INC_NONFINITE; }
    real rn = norm2(rc, rc->G);
    if (k == 0) {
      /* reference force: the residual at the predictor, the nodal loads, and the element
       * forces before internal and external parts cancel (a pressure-loaded membrane at
       * rest has R = P: their assembled difference is no scale at all) */
      real pn = norm2(rc, rc->Pn), es = ebe_force_scale2(rc->e);
      timing_start(PH_GMRES_REDUCE);
      comm_allreduce_sum(rc->t, &es, 1);
      timing_stop(PH_GMRES_REDUCE);
      ref = fmax(rn, fmax(pn, (rc->dynamic ? 1.0 + rc->alpha : 1.0) * sqrt(es)));
      if (ref == 0) ref = 1;
    } else {
      for (lidx i = 0; i < n; i++) rc->gwork[i] = rc->u1[i] - rc->u0[i];
      incn = norm2(rc, rc->gwork);
    }
    timing_stop(PH_CONVERGENCE);
    if (!isfinite(rn)) return INC_NONFINITE;
    rc->last_res = rn / ref;
    if (rc->trace_newton && rc->rank == 0) {
      long sc[3], ch = ebe_state_changes(rc->e, sc);
      fprintf(stderr, "  newton %d: |G|/ref %.3e  |du| %.3e  |u1-u0| %.3e  states (rank 0): %ld changed, %ld wrinkled, %ld slack, %ld slack cables\n",
              k, rn / ref, dun, incn, ch, sc[0], sc[1], sc[2]);
    }
    /* the correction is measured against the increment, or against 1e-3 of the model's
     * size when the increment is smaller than that (a structure at rest: a bag that has
     * settled would otherwise need |du| <= tol |u1 - u0| -> 0 and fail, docs/THEORY.md) */
    /* A residual 1e-3 below the tolerance is accepted with a looser correction test
     * (sqrt(tol)), or without one when the last step cut the residual a millionfold (a
     * linear problem solved in one iteration), never on ref alone: ref holds the predictor's
     * residual, and an absurd predictor (a huge increment) makes any residual look small
     * (the airbag at dt = 1000 s was accepted 3e6 m away while the last correction was half
     * the increment). */
    const real dscale = fmax(incn, rc->disp_floor);
    int conv = rn <= 1e-300 ||
               (rn <= 1e-3 * tol * ref && (k == 0 || dun <= sqrt(tol) * dscale || rn <= 1e-6 * prev_rel * ref)) ||
               (k > 0 && rn <= tol * ref && dun <= ctol * dscale);
    if (conv) return absurd(rc) ? INC_ABSURD : INC_OK;
    /* Backtracking: a Newton step that multiplied the residual (a flat membrane's first
     * step overshoots by orders of magnitude) is halved, up to 6 times, until the
     * residual is below what it was. Also when this evaluation was the lazy, forces-only
     * one (lazy == 1): a step from within 100 tol can blow the residual up 100x (G12's
     * stalled increments, t423); the trial is then decided afresh (lazy again if the last
     * residual was small: forces only). Not on
     * lazy == 2, the same iterate again with its matrices, already tested. */
    if (k > 0 && rn > 2.0 * prev_rel * ref && backtracks < 6 && lazy != 2) {
      lazy = 0;
      trial = 1;
      if (backtracks == 0 && rc->so.globalization == GLOB_LM && rc->dynamic) rc->lm_mu = fmax(1.0, 4.0 * rc->lm_mu);
      backtracks++;
      step_frac *= 0.5;
      timing_start(PH_NEWMARK);
      for (lidx i = 0; i < n; i++) rc->u1[i] -= step_frac * rc->du[i];
      kinematics(rc);
      timing_stop(PH_NEWMARK);
      k--;
      continue;
    }
    if (backtracks == 0 && rc->lm_mu > 0 && !after_trial) {   /* an accepted step: less damping */
      rc->lm_mu *= 0.25;
      if (rc->lm_mu < 1e-3) rc->lm_mu = 0;
    }
    step_frac = 1.0;
    backtracks = 0;
    if (k >= rc->so.max_iter) return INC_NEWTON;
    /* TANGENT=KEPT: a correction from the matrices of the last solve where they serve as
     * well as fresh ones: the residual is already inside NEWTON TOL (only the correction
     * test is left, and any fair estimate of the error passes it), or the predictor of a
     * settled increment is within TANGENT_KEPT_BAND tolerances. Within the band but during
     * a transient (residual above tolerance after a solve) kept matrices stalled Newton on
     * the airbag (14 cut-backs with a band of 10 tol for every iteration): not used there
     * (docs/THEORY.md). */
    const int kept = lazy == 1 && keep && rc->kept_ok &&
                     (rn <= tol * ref || (k == 0 && rn <= TANGENT_KEPT_BAND * tol * ref));
    prev_rel = rn / ref;
    if (lazy == 1 && !kept) { k--; continue; }   /* same iterate again, now with the matrices */
    lazy = 0;
    /* nodal (mass, damping) diagonal of K_eff; element matrices are already stored */
    if (rc->dynamic) hht_nodal_diagonal(&rc->hp, n, rc->M, rc->C, rc->Dg);
    else memset(rc->Dg, 0, (size_t)n * sizeof(real));
    if (rc->dynamic && rc->lm_mu > 0) {
      for (lidx i = 0; i < n; i++) rc->Dg[i] *= 1.0 + rc->lm_mu;
      timing_count(CNT_DAMPED, 1);
    }
    const int use_amg = rc->so.precond == PRECOND_AMG;
    if (kept) timing_count(CNT_KEPT, 1);
    /* with ebe_set_scatter on, the element pass has summed the blocks already */
    if (rc->so.product == PRODUCT_ASSEMBLED && !kept && !rc->e->scatter) {
      timing_start(PH_MATRICES);
      timing_start(PH_MAT_ASSEMBLE);
      lbsr_assemble(rc->lb, rc->d);
      timing_stop(PH_MAT_ASSEMBLE);
      timing_stop(PH_MATRICES);
    }
    if (use_amg) {
      timing_start(PH_MATRICES);
      int ae = amg_assemble(rc->amg, rc->Dg, rc->fixed);
      timing_stop(PH_MATRICES);
      if (ae) return INC_LINEAR;
    }
    rc->kept_ok = 1;
    timing_start(PH_GMRES);
    int fresh = 0;   /* AMG: the hierarchy was built for this matrix */
    if (use_amg) {
      if (amg_should_rebuild(rc->amg, rc->last_its)) {
        if (amg_setup(rc->amg) != PS_OK) { timing_stop(PH_GMRES); return INC_LINEAR; }
        fresh = 1;
      }
    } else {
      const int two = rc->so.precond == PRECOND_TWOLEVEL;
      ebe_precond_setup(&rc->pc, two ? PRECOND_BJACOBI : rc->so.precond, rc->e, rc->t, n, rc->Dg, rc->fixed);
      /* reuse rule: the coarse space is kept across Newton iterations and increments and
       * rebuilt when a solve needs more than twice (+5) the iterations of the first solve
       * after its set-up, or stopped at the cap (docs/SOLVER.md) */
      if (two && (rc->cs_stale || rc->cs_every || rc->cs_ref_its < 0 ||
                  rc->last_its > 2 * rc->cs_ref_its + 5)) {
        timing_start(PH_GMRES_COARSE_SETUP);
        coarse_setup(rc->cs, rc->u1, rc->Dg, rc->fixed);
        timing_stop(PH_GMRES_COARSE_SETUP);
        timing_count(CNT_COARSE_SETUPS, 1);
        rc->cs_stale = 0;
        rc->cs_ref_its = -1;
      }
    }
    for (lidx i = 0; i < n; i++) { rc->gwork[i] = -rc->G[i]; rc->du[i] = 0.0; }
    /* linear tolerance: fixed, or the Eisenstat-Walker forcing term (hht.h) */
    real eta = rc->so.gmres_tol;
    if (rc->so.forcing == FORCING_EW) {
      /* the half-step polish once the residual is inside Newton's tolerance
       * (hht_ew_forcing, docs/THEORY.md) */
      eta = hht_ew_forcing(k, rn, rc->res_prev, rc->eta_prev, rc->so.gmres_tol, tol * ref);
      /* residual inside the tolerance and the correction test failed after a half-step
       * already: the next correction is about eta times this one, so ask for what passes the
       * test in one more iteration (half-steps alone took 5-8 iterations of ratio 1/2 on
       * G12's soft fabric, where a residual of 1e-7 ref moves nodes by 1e-5 m; the first
       * half-step stays, as one is usually enough: the airbag's GMRES iterations grew by a
       * third when every polish was targeted) */
      if (k > 0 && rn <= tol * ref && dun > 0 && polished++ > 0) {
        const real target = ctol * fmax(incn, rc->disp_floor);
        eta = fmax(rc->so.gmres_tol, fmin(eta, 0.5 * target / dun));
      }
      rc->eta_prev = eta;
    }
    rc->res_prev = rn;
    gmres_op op = {n, op_apply,
                   use_amg ? op_precond_amg : rc->so.precond == PRECOND_TWOLEVEL ? op_precond_twolevel : op_precond,
                   op_dots, rc};
    /* du = 0 above; the Newton test is on the true nonlinear residual, so GMRES may stop on
     * its Givens estimate */
    gmres_opts go = {eta, 0.0, rc->so.restart, rc->so.max_gmres, 1, 1};
    gmres_result gr;
    gmres_solve(&op, rc->gwork, rc->du, &go, gmres_workspace(rc, go.restart), &gr);
    if (use_amg && !fresh && gr.reason == GMRES_DIVERGED_ITS) {
      /* a lagged hierarchy that left GMRES at its cap gives a poor Newton step: rebuild it
       * and solve again (the airbag's first 20 steps: 887 Newton iterations, 9 cut-backs and
       * 98 GMRES iterations per Newton iteration with the lagged solves kept, against 569, 4
       * and 17 rebuilding every time; docs/SOLVER.md) */
      rc->gmres_its_inc += gr.iterations;
      timing_count(CNT_GMRES, gr.iterations);
      if (amg_setup(rc->amg) != PS_OK) { timing_stop(PH_GMRES); return INC_LINEAR; }
      memset(rc->du, 0, (size_t)n * sizeof(real));
      gmres_solve(&op, rc->gwork, rc->du, &go, rc->gmres_work, &gr);
    }
    if (!use_amg && rc->precond_auto && gr.reason == GMRES_DIVERGED_ITS) {
      /* the default block Jacobi stalled (a prestressed flat disc of 3072 M3D4, the settled
       * G12 at large increments): AMG from here, on matrices stored for it (the pass that
       * scatters into the local blocks keeps none), the same iterate evaluated again */
      timing_stop(PH_GMRES);
      rc->gmres_its_inc += gr.iterations;
      timing_count(CNT_GMRES, gr.iterations);
      if (precond_fallback(rc, t1) != PS_OK) return INC_LINEAR;
      lazy = 0;
      k--;
      continue;
    }
    timing_stop(PH_GMRES);
    if (rc->trace_newton && rc->rank == 0)
      fprintf(stderr, "    gmres: eta %.3e  %d iterations  %s  |r|/|b| %.3e%s\n", eta, gr.iterations,
              gmres_reason_name(gr.reason), gr.rnorm / fmax(gr.rnorm0, 1e-300), kept ? "  (kept matrices)" : "");
    rc->last_its = gr.reason == GMRES_CONVERGED ? gr.iterations : go.max_it;
    if (rc->cs && rc->cs_ref_its < 0) rc->cs_ref_its = rc->last_its;
    if (gr.reason == GMRES_DIVERGED_NANORINF) return INC_NONFINITE;
    rc->gmres_its_inc += gr.iterations;
    timing_count(CNT_GMRES, gr.iterations);
    timing_count_max(CNT_GMRES_MAX, gr.iterations);
    timing_count(CNT_NEWTON, 1);
    rc->newton_its_inc++;
    timing_start(PH_NEWMARK);
    for (lidx i = 0; i < n; i++) rc->u1[i] += rc->du[i];
    kinematics(rc);
    timing_stop(PH_NEWMARK);
    timing_start(PH_CONVERGENCE);
    dun = norm2(rc, rc->du);
    timing_stop(PH_CONVERGENCE);
  }
}

/* ---------- outputs ---------- */

/* Energy balance (docs/OUTPUT.md, docs/THEORY.md). The forces of a converged state u, v (element
 * mode, localized) whose Q = R - P (system mode) is known, at the load magnitudes in force:
 * applied P = P_elem + Pn (pressure, drag, gravity, point loads), internal R = Q + P, damping
 * D = C v (lumped). Collective. */
static void energy_forces(run_ctx *rc, const real *u, const real *v, const real *Q, real *R, real *P, real *D)
{
  ebe_load_for_elems(rc->e, u, v, rc->en_Pe);
  comm_globalize(rc->t, rc->en_Pe, 3);
  for (lidx i = 0; i < rc->n; i++) {
    P[i] = rc->en_Pe[i] + rc->Pn[i];
    R[i] = Q[i] + P[i];
    D[i] = rc->dynamic ? rc->C[i] * v[i] : 0.0;
  }
  if (rc->rate) {   /* collective: the same on every rank */
    /* BETA damping: R holds the damping stress's forces too; they go to D, and R keeps the
     * elastic forces of a pass without them (the element loads as above) */
    if (!rc->en_Fel) rc->en_Fel = vec(rc->nl);
    ebe_set_rate(rc->e, 0);
    ebe_force_for_elems(rc->e, u, v, 1.0, 0.0, 0, rc->en_Fel);
    ebe_set_rate(rc->e, 1);
    comm_globalize(rc->t, rc->en_Fel, 3);
    for (lidx i = 0; i < rc->n; i++) {
      const real rel = rc->en_Fel[i] + rc->en_Pe[i];
      D[i] += R[i] - rel;
      R[i] = rel;
    }
  }
}

/* Step start: the forces of the converged state u0, v0 at step time 0 (Q0 holds R - P there). */
static void energy_start(run_ctx *rc)
{
  if (!rc->en_R) return;
  energy_forces(rc, rc->u0, rc->v0, rc->Q0, rc->en_R, rc->en_P, rc->en_D);
  real ke = 0;
  if (rc->dynamic)
    for (lidx i = 0; i < rc->n; i++) ke += 0.5 * rc->M[i] * rc->v0[i] * rc->v0[i];
  comm_allreduce_sum(rc->t, &ke, 1);
  rc->en_ke0 = ke;
  rc->en_wint = rc->en_wext = rc->en_wdamp = 0;
}

/* An accepted increment u0 -> u1 whose Q1 = R - P is in Q0 already (before u1, v1 are taken):
 * the trapezoidal works of the three forces over u1 - u0 at the free dofs, the kinetic energy
 * of v1, one row at time t. */
static void energy_accept(run_ctx *rc, real t)
{
  if (!rc->en_R) return;
  real *R1 = rc->gwork, *P1 = rc->du, *D1 = rc->G;   /* free after the increment converged */
  energy_forces(rc, rc->u1, rc->v1, rc->Q0, R1, P1, D1);
  real s[4] = {0, 0, 0, 0};
  for (lidx i = 0; i < rc->n; i++) {
    if (rc->dynamic) s[3] += 0.5 * rc->M[i] * rc->v1[i] * rc->v1[i];
    if (rc->fixed[i]) continue;
    const real du = rc->u1[i] - rc->u0[i];
    s[0] += 0.5 * (rc->en_R[i] + R1[i]) * du;
    s[1] += 0.5 * (rc->en_P[i] + P1[i]) * du;
    s[2] += 0.5 * (rc->en_D[i] + D1[i]) * du;
  }
  comm_allreduce_sum(rc->t, s, 4);
  rc->en_wint += s[0]; rc->en_wext += s[1]; rc->en_wdamp += s[2];
  memcpy(rc->en_R, R1, (size_t)rc->n * sizeof(real));
  memcpy(rc->en_P, P1, (size_t)rc->n * sizeof(real));
  memcpy(rc->en_D, D1, (size_t)rc->n * sizeof(real));
  if (rc->energy_log) {
    const real bal = s[3] + rc->en_wint + rc->en_wdamp - rc->en_wext - rc->en_ke0;
    csvlog_row(rc->energy_log, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, s[3], rc->en_wint, rc->en_wext,
               rc->en_wdamp, bal);
  }
}

/* One row of OUT/increments.csv (rank 0; docs/OUTPUT.md): the attempt of increment inc of
 * step s that ended at step time t1 with increment h, its Newton and GMRES iterations, the
 * error ratio (automatic increments; 0 otherwise) and what became of it. */
static void inc_log_row(run_ctx *rc, int s, long long inc, real t1, real h, real est, const char *status)
{
  if (!rc->inc_log) return;
  timing_start(PH_IO);
  csvlog_row(rc->inc_log, "%d,%lld,%.17g,%.17g,%d,%lld,%.17g,%s\n", s + 1, inc, t1, h, rc->newton_its_inc,
             rc->gmres_its_inc, est, status);
  timing_stop(PH_IO);
}

/* Reaction forces of the accepted state (u0, v0, a0 just taken from the increment; F and Pn
 * of its last evaluation): what the supports apply to the structure,
 * RF = M a + C v + R(u, v) - P(u, v, t) at the fixed dofs (statics: R - lambda P), so that the
 * applied loads plus the reactions balance the inertia and damping forces. Free dofs: 0. With
 * MASS=CONSISTENT the consistent part is that of the HHT-weighted velocity, as in the residual. */
static void reaction_forces(run_ctx *rc)
{
  const real w = rc->dynamic ? 1.0 + rc->alpha : 1.0;
  for (lidx i = 0; i < rc->n; i++) {
    if (!rc->fixed[i]) { rc->rf[i] = 0.0; continue; }
    real r = rc->F[i] / w - rc->Pn[i];
    if (rc->dynamic) r += rc->M[i] * rc->a0[i] + rc->C[i] * rc->v0[i] + (rc->consistent ? rc->ml[i] : 0.0);
    rc->rf[i] = r;
  }
}

static int write_frame(run_ctx *rc, real time)
{
  decomp *d = rc->d;
  vtk_piece p = {d->nloc, NULL, d->X, rc->u0, rc->v0, rc->ncell, rc->cell_type, rc->cell_ptr,
                 rc->cell_conn, rc->cell_id, d->rank, time, NULL, NULL, NULL, NULL};
  ebe_cells_for_elems(rc->e, rc->u0, &p);
  gidx *ids = ps_malloc((size_t)(d->nloc + 1) * sizeof *ids);
  for (lidx i = 0; i < d->nloc; i++) ids[i] = rc->m->node_id[d->gnode[i]];
  p.node_id = ids;
  int err = vtk_write_piece(rc->o->outdir, rc->frame, &p);
  free(ids);
  if (rc->rank == 0 && !err) {
    if (rc->frame >= rc->nframe_cap) {
      rc->nframe_cap = 2 * rc->nframe_cap + 16;
      rc->frame_times = ps_realloc(rc->frame_times, (size_t)rc->nframe_cap * sizeof(real));
    }
    rc->frame_times[rc->frame] = time;
    err = vtk_write_pvtu(rc->o->outdir, rc->frame, d->nranks);
    if (!err) err = vtk_write_pvd(rc->o->outdir, rc->frame + 1, rc->frame_times);
  }
  err = comm_allreduce_int_max(rc->t, err);
  rc->frame++;
  return err ? PS_EINPUT : PS_OK;
}

static void build_cells(run_ctx *rc)
{
  decomp *d = rc->d;
  rc->ncell = d->nelem;
  rc->cell_type = ps_malloc((size_t)(d->nelem + 1) * sizeof(int));
  rc->cell_id = ps_malloc((size_t)(d->nelem + 1) * sizeof(gidx));
  rc->cell_ptr = ps_malloc((size_t)(d->nelem + 1) * sizeof(lidx));
  rc->cell_conn = ps_malloc((size_t)(d->nslot + 1) * sizeof(lidx));
  lidx c = 0, k = 0;
  rc->cell_ptr[0] = 0;
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    for (lidx i = 0; i < b->nelem; i++, c++) {
      rc->cell_type[c] = b->type;
      rc->cell_id[c] = b->elem_id[i];
      for (int a = 0; a < b->nnode; a++) rc->cell_conn[k++] = b->conn[(size_t)i * b->nnode + a];
      rc->cell_ptr[c + 1] = k;
    }
  }
}

/* Collective: make the output directory (rank 0) and agree on the outcome. */
static int mkdir_p_all(run_ctx *rc, const char *dir)
{
  int bad = 0;
  if (rc->rank == 0) bad = ps_mkdir_p(dir, 1) != 0;
  MPI_Bcast(&bad, 1, MPI_INT, 0, rc->comm);
  return bad ? ps_error(PS_EINPUT, "cannot write to output directory '%s'", dir) : PS_OK;
}

/* ---------- the run ---------- */


static void initial_acceleration(run_ctx *rc, real t, real ramp)
{
  timing_start(PH_INIT_ACCEL);
  ebe_set_time(rc->e, rc->m, t, ramp);
  nodal_loads(rc, t, ramp, rc->Pn);
  comm_localize(rc->t, rc->u0, 3);
  comm_localize(rc->t, rc->v0, 3);
  ebe_force_for_elems(rc->e, rc->u0, rc->v0, 1.0, 0.0, 0, rc->F);
  comm_globalize(rc->t, rc->F, 3);
  for (lidx i = 0; i < rc->n; i++) {
    rc->Q0[i] = rc->F[i] - rc->Pn[i];
    rc->a0[i] = (rc->fixed[i] || rc->M[i] <= 0) ? 0.0 : -(rc->Q0[i] + rc->C[i] * rc->v0[i]) / rc->M[i];
  }
  if (rc->consistent) {
    /* (M_lumped + dM) a0 = -(Q0 + C v0 + dC v0): GMRES on the mass (its condition number is
     * a few, so a handful of iterations), started from the lumped answer */
    for (lidx l = 0; 3 * l < rc->n; l++)
      for (int c = 0; c < 3; c++) { rc->zl[6 * l + c] = 0.0; rc->zl[6 * l + 3 + c] = rc->v0[3 * l + c]; }
    mass_product(rc, rc->zl, rc->ml);
    for (lidx i = 0; i < rc->n; i++)
      rc->gwork[i] = (rc->fixed[i] || rc->M[i] <= 0) ? 0.0 : -(rc->Q0[i] + rc->C[i] * rc->v0[i] + rc->ml[i]);
    gmres_op op = {rc->n, op_mass, op_mass_precond, op_dots, rc};
    gmres_opts go = {1e-13, 0.0, 30, 300, 0, 0};
    gmres_result gr;
    gmres_solve(&op, rc->gwork, rc->a0, &go, gmres_workspace(rc, go.restart), &gr);
  }
  timing_stop(PH_INIT_ACCEL);
}

static void progress_line(run_ctx *rc, int s, long long inc, real t, real T, real h, double t_start)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  double el = ts.tv_sec + 1e-9 * ts.tv_nsec - t_start;
  double frac = T > 0 ? t / T : 1;
  char eta[32]; timing_eta_text(eta, el, frac);
  /* on a terminal one line rewritten in place; with --progress one line per increment */
  fprintf(stderr, "%sstep %d inc %lld  t=%.5g/%.5g  dt %.3g  newton %d  gmres %lld  res %.2e  ETA %s%s",
          rc->o->progress == 2 ? "" : "\r", s + 1, inc, t, T, h, rc->newton_its_inc, rc->gmres_its_inc,
          rc->last_res, eta, rc->o->progress == 2 ? "\n" : "   ");
}

int solver_run(MPI_Comm comm, const model *m, decomp *d, const solver_opts_run *o, solver_summary *sum)
{
  run_ctx rcs = {0}, *rc = &rcs;
  rc->comm = comm; rc->m = m; rc->d = d; rc->o = o; rc->t = d->trace; rc->rank = d->rank;
  rc->n = 3 * d->nown; rc->nl = 3 * d->nloc;
  memset(sum, 0, sizeof *sum);
  sum->failed_step = -1;
  ebe_create(d, &rc->e);
  rc->last_its = -1;
  rc->trace_newton = env()->trace_newton;
  {
    /* 1e-3 of the reference configuration's bounding-box diagonal per node, as a norm over
     * the nodes (a field of that size at every node); 0 for a single point */
    real lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, L2 = 0;
    for (gidx i = 0; i < m->nnode; i++)
      for (int c = 0; c < 3; c++) {
        lo[c] = fmin(lo[c], m->X[3 * i + c]);
        hi[c] = fmax(hi[c], m->X[3 * i + c]);
      }
    for (int c = 0; c < 3 && m->nnode > 0; c++) L2 += (hi[c] - lo[c]) * (hi[c] - lo[c]);
    rc->disp_floor = fmax(1e-3 * sqrt(L2 * (real)m->nnode), 1e-300);
    rc->model_size = fmax(sqrt(L2), 1e-300);
  }
  rc->inject_rank = env()->inject_rank;
  rc->inject_inc = env()->inject_inc;
  int need_amg = 0, need_two = 0, need_lb = 0;
  for (int s = 0; s < m->nstep; s++) {
    const solver_opts so = solver_step_opts(m, s, o);
    need_amg |= so.precond == PRECOND_AMG;
    need_two |= so.precond == PRECOND_TWOLEVEL;
    need_lb |= so.product == PRODUCT_ASSEMBLED;
  }
  if (need_lb) {
    timing_start(PH_COMM_SETUP);
    lbsr_create(d, &rc->lb);
    timing_stop(PH_COMM_SETUP);
  }
  if (need_two) {
    /* PARASOL_COARSE_NODES (nodes per aggregate, default 64), PARASOL_COARSE_MODES (3 or 6),
     * PARASOL_COARSE_CYCLE (add or mult), PARASOL_COARSE_REBUILD (lag or every): experiment
     * switches, docs/SOLVER.md */
    const char *s;
    int npa = (s = env()->coarse_nodes) ? atoi(s) : 64;
    int modes = (s = env()->coarse_modes) ? atoi(s) : 6;
    rc->cs_mult = (s = env()->coarse_cycle) && !strcmp(s, "mult");
    rc->cs_every = (s = env()->coarse_rebuild) && !strcmp(s, "every");
    timing_start(PH_COMM_SETUP);
    int ce = coarse_create(d, npa, modes, &rc->cs);
    timing_stop(PH_COMM_SETUP);
    if (ce) { ebe_destroy(&rc->e); return ce; }
    rc->cs_stale = 1;
    rc->cs_ref_its = -1;
  }
  if (need_amg) {
    timing_start(PH_COMM_SETUP);
    int ae = amg_create(comm, d, &rc->amg);
    timing_stop(PH_COMM_SETUP);
    if (ae) { ebe_destroy(&rc->e); return ae; }
  }
  lidx nl = rc->nl, n = rc->n;
  rc->u0 = vec(nl); rc->v0 = vec(nl); rc->a0 = vec(nl);
  rc->u1 = vec(nl); rc->v1 = vec(nl); rc->a1 = vec(nl);
  rc->F = vec(nl); rc->xl = vec(nl); rc->yl = vec(nl);
  rc->G = vec(n); rc->du = vec(n); rc->Q0 = vec(n); rc->Pn = vec(n); rc->Dg = vec(n);
  rc->gwork = vec(n); rc->fixval = vec(n);
  if (need_two) rc->pw = vec(n);   /* only the two-level cycle uses it */
  rc->fixed = ps_calloc((size_t)n + 1, 1);
  rc->M = vec(nl); rc->C = vec(nl);

  /* lumped mass and damping, per dof (system mode) */
  timing_start(PH_SETUP);
  {
    real *mn = vec(d->nloc), *dm = vec(d->nloc);
    ebe_lumped_mass(rc->e, mn, dm);
    for (lidx i = 0; i < d->nloc; i++)
      for (int c = 0; c < 3; c++) { rc->M[3 * i + c] = mn[i]; rc->C[3 * i + c] = dm[i]; }
    free(mn); free(dm);
    comm_globalize(rc->t, rc->M, 3);
    comm_globalize(rc->t, rc->C, 3);
  }
  /* initial velocities: set on every local copy */
  for (gidx k = 0; k < m->niv; k++) {
    lidx l = decomp_local(d, m->init_vel[k].node);
    if (l >= 0) rc->v0[3 * l + m->init_vel[k].dof] = m->init_vel[k].value;
  }
  build_cells(rc);
  timing_stop(PH_SETUP);

  int err = 0;
  int want_out = 0;
  for (int s = 0; s < m->nstep; s++)
    want_out |= m->steps[s].output_freq > 0 || m->output_freq > 0 || m->steps[s].output_interval > 0 || m->output_interval > 0;
  for (int s = 0; s < m->nstep; s++) want_out |= m->steps[s].nprint + m->nprint > 0;
  want_out |= o->checkpoint_every > 0;
  if (want_out && (err = mkdir_p_all(rc, o->outdir)) != 0) goto done;
  timing_start(PH_IO);
  if (want_out && rc->rank == 0) {
    /* the increment log: truncated by a fresh run, appended to by a restart */
    char path[1100];
    snprintf(path, sizeof path, "%s/increments.csv", o->outdir);
    rc->inc_log = csvlog_open(path, "step,increment,time,dt,newton,gmres,error,status\n", o->restart != NULL);
    snprintf(path, sizeof path, "%s/energy.csv", o->outdir);
    rc->energy_log = csvlog_open(path, "time,kinetic,internal,external,damping,balance\n", o->restart != NULL);
  }
  csvlog *logs[2] = {rc->inc_log, rc->energy_log};
  err = csvlog_check(comm, logs, 2);
  {   /* every rank keeps the balance when rank 0 writes it */
    int on = rc->energy_log != NULL;
    MPI_Bcast(&on, 1, MPI_INT, 0, comm);
    if (on) { rc->en_R = vec(n); rc->en_P = vec(n); rc->en_D = vec(n); rc->en_Pe = vec(nl); }
  }
  timing_stop(PH_IO);
  if (err) goto done;

  /* --restart: the state, counters and output positions of the checkpoint */
  ckpt_meta rs;
  memset(&rs, 0, sizeof rs);
  int resuming = 0, s0 = 0;
  if (o->restart) {
    real *ft = NULL;
    timing_start(PH_IO);
    err = checkpoint_read(comm, o->restart, m, d, &rs, &ft, rc->u0, rc->v0, rc->a0, rc->Q0);
    timing_stop(PH_IO);
    if (err) goto done;
    resuming = 1; s0 = rs.step;
    rc->frame = rc->nframe_cap = rs.nframe;
    rc->frame_times = ft;
    sum->increments = rc->inc_global = rs.total_inc; sum->newton = rs.newton; sum->gmres = rs.gmres; sum->cutbacks = rs.cutbacks;
  }
  const long long kill_after = env()->kill_after;  /* test hook: SIGKILL after N increments */

  struct timespec ts0;
  clock_gettime(CLOCK_MONOTONIC, &ts0);
  double wall0 = ts0.tv_sec + 1e-9 * ts0.tv_nsec;
  real time_total = 0;
  for (int s = 0; s < s0; s++) time_total += m->steps[s].total;
  for (int s = s0; s < m->nstep && !err; s++) {
    const step *st = &m->steps[s];
    step_setup(rc, s);
    rc->dynamic = st->kind == STEP_DYNAMIC;
    /* BETA damping acts in dynamic steps */
    rc->rate = comm_allreduce_int_max(rc->t, ebe_set_rate(rc->e, rc->dynamic)) && rc->dynamic;
    rc->alpha = rc->dynamic ? st->alpha : 0.0;
    rc->consistent = rc->dynamic && rc->so.mass == MASS_CONSISTENT;
    if (rc->consistent && !rc->zl) { rc->zl = vec(2 * nl); rc->ml = vec(nl); }
    /* the reader has checked every element's reference, so this is a safeguard; collective */
    if (comm_allreduce_int_max(rc->t, ebe_set_mass(rc->e, rc->consistent, 0.0, 0.0) != KERN_OK)) {
      err = ps_error(PS_EINPUT, "step %d: an element's consistent mass matrix is degenerate", s + 1);
      break;
    }
    rc->mass_ca = 0.0;
    int ofreq = st->output_freq ? st->output_freq : m->output_freq;
    if (st->output_interval > 0) ofreq = 0;   /* the step's TIME INTERVAL overrides a model FREQUENCY */
    const real oiv = ofreq > 0 ? 0.0 : (st->output_interval > 0 ? st->output_interval : m->output_interval);
    /* history: model-level and step-level requests */
    int np = st->nprint + m->nprint;
    node_print *pr = ps_malloc((size_t)(np + 1) * sizeof *pr);
    if (m->nprint) memcpy(pr, m->prints, (size_t)m->nprint * sizeof *pr);
    if (st->nprint) memcpy(pr + m->nprint, st->prints, (size_t)st->nprint * sizeof *pr);
    timing_start(PH_IO);
    if (resuming && rc->rank == 0) err = history_resume(m, o->outdir, &rs, time_total + rs.t);
    MPI_Bcast(&err, 1, MPI_INT, 0, comm);
    if (!err && np > CKPT_MAX_HIST && o->checkpoint_every > 0)
      err = ps_error(PS_EINPUT, "checkpoints keep at most %d *NODE PRINT files per step; this step has %d",
                     CKPT_MAX_HIST, np);
    if (!err) err = history_open(comm, m, d, pr, np, o->outdir, s > 0 || resuming, &rc->hist);
    free(pr);
    if (!err && (ofreq > 0 || oiv > 0) && rc->frame == 0) err = write_frame(rc, time_total);
    free(rc->rf);
    rc->rf = !err && history_wants_rf(&rc->hist) ? vec(n) : NULL;
    timing_stop(PH_IO);
    if (err) break;
    /* the new step's loads apply from its start: Q0 and a0 from them (a resumed step has
     * them from the checkpoint) */
    if (rc->dynamic && !resuming) initial_acceleration(rc, 0.0, 1.0);

    /* Increments. DIRECT: the deck's increment, halved on a Newton failure and grown back to
     * it after easy increments (static: up to the step time, Abaqus's default maximum). Without
     * DIRECT, dynamic steps are automatic: the local error estimate sets each increment within
     * [dt_min, dt_max], a Newton failure cuts it to a quarter, and increments land on the
     * TIME INTERVAL output times (docs/THEORY.md "Automatic increments"). Static steps
     * without DIRECT keep the easy-increment doubling, bounded by dt_min and dt_max. */
    real dt_lo, dt_hi;
    step_dt_bounds(st, &dt_lo, &dt_hi);
    const int autodyn = rc->dynamic && !st->direct;
    const real err_tol = st->err_tol > 0 ? st->err_tol : STEP_ERROR_TOL_DEFAULT;
  const int newton_target = st->newton_target > 0 ? st->newton_target : STEP_NEWTON_TARGET_DEFAULT;
  rc->corr_tol = autodyn ? NEWTON_CORRECTION_FRACTION * err_tol : 0.0;
    real t = 0, T = st->total, dt = st->dt;
    const real dt_max = st->direct ? st->dt : dt_hi;
    long long inc = 0;
    int easy = 0;
    if (resuming) {
      t = rs.t; inc = rs.inc; dt = rs.dt; easy = rs.easy;
      comm_localize(rc->t, rc->u0, 3);
      comm_localize(rc->t, rc->v0, 3);
      resuming = 0;
    }
    real frame_next = history_next_time(t, oiv);
    timing_start(PH_IO);
    energy_start(rc);
    timing_stop(PH_IO);
    history_schedule(&rc->hist, t);
    while (t < T * (1 - 1e-12) && !err) {
      real h = fmin(dt, T - t);
      const real h_plan = h;
      if (autodyn) {
        /* land on the next output time or the step's end; one that the increment would miss by
         * under a quarter of it is reached by this increment (stretched up to 1.25 h), so that
         * no sliver of an increment is left for the next one (a 3e-6 s remainder failed Newton
         * at NEWTON TOL 1e-10 on t425's oscillator) */
        const real tn = fmin(fmin(frame_next, history_next(&rc->hist)), T);
        if (t + h > tn - 0.25 * h) h = tn - t;
      }
      int cut = 0, rejected = 0, absurd_seen = 0, r;
      real est = 0;
      for (;;) {
        rc->hp = hht_params_make(rc->alpha, h);
        rc->cv = rc->hp.cv;
        if (rc->consistent) {
          /* the element matrices carry dM / (beta h^2): kept ones are stale once h changes */
          if (rc->hp.ca != rc->mass_ca) rc->kept_ok = 0;
          rc->mass_ca = rc->hp.ca;
          ebe_set_mass(rc->e, 1, rc->hp.ca, (1.0 + rc->alpha) * rc->hp.cv);
        }
        real ramp = rc->dynamic ? 1.0 : (t + h) / T;
        r = newton(rc, t + h, ramp);
        timing_start(PH_CONVERGENCE);
        r = comm_allreduce_int_max(rc->t, r);
        timing_stop(PH_CONVERGENCE);
        if (r == INC_OK && autodyn) {
          /* the local error estimate, against the increment (or the model's scale at rest) */
          timing_start(PH_CONVERGENCE);
          real e2 = hht_local_error2(&rc->hp, n, rc->a0, rc->a1, rc->fixed);
          for (lidx i = 0; i < n; i++) rc->gwork[i] = rc->fixed[i] ? 0.0 : rc->u1[i] - rc->u0[i];
          real d2 = dot_local(rc->gwork, rc->gwork, n);
          real red[2] = {e2, d2};
          timing_start(PH_GMRES_REDUCE);
          comm_allreduce_sum(rc->t, red, 2);
          timing_stop(PH_GMRES_REDUCE);
          timing_stop(PH_CONVERGENCE);
          est = sqrt(red[0]) / (err_tol * fmax(sqrt(red[1]), rc->disp_floor));
          if (est > 1.0) {
            inc_log_row(rc, s, inc + 1, t + h, h, est, "rejected");
            if (h <= dt_lo * (1 + 1e-9)) { r = INC_ERROR; break; }
            /* rejected for accuracy: redo with the controller's increment (no trace in the outputs) */
            rejected++;
            timing_count(CNT_REJECTED, 1);
            rc->kept_ok = 0;
            h = fmax(dt_lo, h * hht_dt_factor(est, rc->newton_its_inc, rc->so.max_iter, newton_target, 1));
            if (rejected > 20) { r = INC_ERROR; break; }
            continue;
          }
        }
        if (r == INC_OK) break;
        inc_log_row(rc, s, inc + 1, t + h, h, 0.0, "cut-back");
        /* once an attempt was absurd, that is the reason the cut-backs end with */
        absurd_seen |= r == INC_ABSURD;
        if (absurd_seen) r = INC_ABSURD;
        if (cut >= o->max_cutbacks) break;
        if (!st->direct && h <= dt_lo * (1 + 1e-9)) break;   /* at the minimum increment */
        cut++;
        rc->kept_ok = 0;
        sum->cutbacks++;
        timing_count(CNT_CUTBACKS, 1);
        h *= autodyn ? HHT_DT_SHRINK : 0.5;
        if (!st->direct) h = fmax(dt_lo, h);
        easy = 0;
      }
      if (r != INC_OK) {
        /* the last converged state is u0, v0, a0: write it for a look and a restart */
        char where[1200] = "";
        ckpt_meta cm = {s, inc, t, dt, easy, sum->increments, sum->newton, sum->gmres, sum->cutbacks,
                        rc->frame, rc->hist.n, {0}};
        if (rc->rank == 0) history_offsets(&rc->hist, cm.hist_bytes, CKPT_MAX_HIST);
        int e2 = mkdir_p_all(rc, o->outdir);
        if (!e2) e2 = checkpoint_write(comm, o->outdir, m, d, &cm, rc->frame_times, rc->u0, rc->v0, rc->a0,
                                       rc->Q0, where, sizeof where);
        if (!e2 && (ofreq > 0 || oiv > 0)) e2 = write_frame(rc, time_total + t);
        sum->failed_step = s;
        snprintf(sum->reason, sizeof sum->reason,
                 "step %d at t=%.6g: %s after %d cut-backs (increment %.3g); last converged state %s%s",
                 s + 1, time_total + t, inc_reason[r], cut, h, e2 ? "could not be written" : "written to ",
                 e2 ? "" : where);
        err = ps_error(PS_ENUMERIC, "%s", sum->reason);
        break;
      }
      /* accept */
      timing_start(PH_NEWMARK);
      const real w = 1.0 + rc->alpha;
      for (lidx i = 0; i < n; i++) rc->Q0[i] = rc->F[i] / w - rc->Pn[i];
      timing_stop(PH_NEWMARK);
      timing_start(PH_IO);
      energy_accept(rc, time_total + t + h);
      timing_stop(PH_IO);
      timing_start(PH_NEWMARK);
      memcpy(rc->u0, rc->u1, (size_t)nl * sizeof(real));
      if (rc->dynamic) {
        memcpy(rc->v0, rc->v1, (size_t)nl * sizeof(real));
        memcpy(rc->a0, rc->a1, (size_t)nl * sizeof(real));
      }
      timing_stop(PH_NEWMARK);
      inc_log_row(rc, s, inc + 1, t + h, h, est, "accepted");
      t += h; inc++;
      sum->increments++;
      rc->inc_global = sum->increments;
      sum->newton += rc->newton_its_inc;
      sum->gmres += rc->gmres_its_inc;
      sum->final_residual = rc->last_res;
      timing_count(CNT_STEPS, 1);
      if (autodyn) {
        /* NEWTON TARGET: an increment of more Newton iterations than the target makes the next
         * one smaller, unless the last such cut gave this same count (a count that smaller
         * increments do not lower, such as the airbag's 4 from its predictor: the increment is
         * then held, not cut again). easy holds the count of that last cut here (0: none;
         * checkpointed, so that a restart takes the same increments). */
        const int nw = rc->newton_its_inc;
        int tg = newton_target, hold = 0;
        if (nw > tg) {
          if (easy == nw) { tg = 0; hold = 1; } else easy = nw;
        } else easy = 0;
        real f = hht_dt_factor(est, nw, rc->so.max_iter, tg, cut > 0);
        if (hold) f = fmin(f, 1.0);
        real next = h * f;
        if (h < h_plan && cut == 0 && rejected == 0) next = fmax(next, h_plan * fmin(f, 1.0));   /* clipped to land on an output time */
        dt = fmin(dt_hi, fmax(dt_lo, next));
      } else {
        /* grow back after easy increments. easy: converged without a cut and with a quarter of
         * the iteration budget to spare (a fast transient like the airbag needs ~14 of 20 at
         * every increment: a stricter rule would leave it at the cut increment for good); one
         * iteration always counts, or MAX ITER=1 would never grow back */
        if (cut == 0 && (4 * rc->newton_its_inc <= 3 * rc->so.max_iter || rc->newton_its_inc <= 1)) easy++; else easy = 0;
        if (cut > 0) dt = h;
        else if (easy >= 3 && dt < dt_max) { dt = fmin(2 * dt, dt_max); easy = 0; }
      }
      timing_start(PH_IO);
      /* the last increment of a step is always printed: with cut-backs the increment count
       * need not be a multiple of the frequency, and the final state must be there */
      const int last = t >= T * (1 - 1e-12);
      if (rc->rf) reaction_forces(rc);
      err = history_write(comm, m, &rc->hist, (int)inc, t, time_total + t, rc->u0, rc->rf, last);
      if (!err) err = csvlog_check(comm, logs, 2);
      const int frame_due = ofreq > 0 ? inc % ofreq == 0 : oiv > 0 && t >= frame_next - 1e-9 * oiv;
      if (oiv > 0 && frame_due) frame_next = history_next_time(t, oiv);
      if (!err && frame_due) {
        comm_localize(rc->t, rc->v0, 3);
        err = write_frame(rc, time_total + t);
      }
      timing_stop(PH_IO);
      if (!err && o->checkpoint_every > 0 && sum->increments % o->checkpoint_every == 0) {
        ckpt_meta cm = {s, inc, t, dt, easy, sum->increments, sum->newton, sum->gmres, sum->cutbacks,
                        rc->frame, rc->hist.n, {0}};
        if (rc->rank == 0) history_offsets(&rc->hist, cm.hist_bytes, CKPT_MAX_HIST);
        timing_start(PH_IO);
        err = checkpoint_write(comm, o->outdir, m, d, &cm, rc->frame_times, rc->u0, rc->v0, rc->a0, rc->Q0,
                               NULL, 0);
        timing_stop(PH_IO);
        /* a restart builds its AMG hierarchy afresh: so does the run that goes on, so both
         * continue with the same bits */
        rc->cs_stale = 1;   /* likewise the coarse space */
        rc->lm_mu = 0;      /* and the Newton damping, which the checkpoint does not hold */
        rc->kept_ok = 0;    /* and the stored matrices */
        if (rc->fell_back) precond_select(rc, s);   /* and block Jacobi, the step's default */
        if (rc->amg) {
          amg_destroy(&rc->amg);
          if (!err) err = amg_create(comm, d, &rc->amg);
          rc->last_its = -1;
        }
      }
      if (o->progress && rc->rank == 0) progress_line(rc, s, inc, t, T, h, wall0);
      if (sum->increments == kill_after) raise(SIGKILL);
    }
    history_close(&rc->hist);
    time_total += T;
  }
  if (o->progress == 1 && rc->rank == 0) fprintf(stderr, "\n");

done:
  sum->elem_evals = timing_counter(CNT_ELEM_EVALS);
  for (int k = 0; k < rc->ngrav; k++) free(rc->Gv[k]);
  free(rc->Gv); free(rc->gamp); free(rc->cl_dof); free(rc->cl_val); free(rc->cl_amp);
  free(rc->u0); free(rc->v0); free(rc->a0); free(rc->u1); free(rc->v1); free(rc->a1);
  free(rc->F); free(rc->xl); free(rc->yl); free(rc->G); free(rc->du); free(rc->Q0); free(rc->Pn);
  free(rc->Dg); ebe_precond_free(&rc->pc); free(rc->gwork); free(rc->fixval); free(rc->fixed); free(rc->M); free(rc->C);
  free(rc->zl); free(rc->ml); free(rc->rf);
  csvlog_close(&rc->inc_log);
  csvlog_close(&rc->energy_log);
  free(rc->en_R); free(rc->en_P); free(rc->en_D); free(rc->en_Pe); free(rc->en_Fel);
  free(rc->cell_type); free(rc->cell_id); free(rc->cell_ptr); free(rc->cell_conn);
  free(rc->frame_times);
  free(rc->gmres_work);
  amg_destroy(&rc->amg);
  coarse_destroy(&rc->cs);
  lbsr_destroy(&rc->lb);
  free(rc->pw);

  ebe_destroy(&rc->e);
  return err;
}

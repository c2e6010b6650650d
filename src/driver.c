/* driver.c: solver.h, the run: its set-up (spaces, vectors, lumped mass, outputs, restart),
 * then per step its opening (loads, BCs, outputs, the initial acceleration) and its
 * increments: each planned, attempted with its rejections and cut-backs, accepted, the next
 * one sized, the outputs and checkpoints written; a step that fails writes its last
 * converged state. The mathematics is in hht.c, the Newton solve in newton.c. */
#include "run_ctx.h"
#include "checkpoint.h"
#include "env.h"
#include "fsutil.h"
#include "timing.h"
#include "vtk.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *inc_reason[] = {"converged", "Newton did not converge", "an element inverted",
                                   "NaN or Inf in the residual", "the AMG preconditioner failed",
                                   "the local error estimate asks for an increment below the minimum",
                                   "an absurd state"};   /* INC_ABSURD: rc->absurd_why says which */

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
  if (o->krylov != KRYLOV_DEFAULT) so.krylov = o->krylov;
  so.product = product_resolve(so.product, so.precond);
  so.krylov = krylov_resolve(so.krylov, so.precond);
  return so;
}

/* ---------- steps ---------- */

static void add_bcs(run_ctx *rc, const bc *b, gidx nb)
{
  for (gidx k = 0; k < nb; k++) {
    lidx l = decomp_local(rc->d, b[k].node);
    if (l < 0 || l >= rc->d->nown) continue;
    rc->fixed[3 * l + b[k].dof] = 1;
    rc->fixval[3 * l + b[k].dof] = b[k].value;
  }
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

/* ---------- outputs ---------- */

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

/* ---------- the run's set-up ---------- */

/* 1e-3 of the reference configuration's bounding-box diagonal per node, as a norm over
 * the nodes (a field of that size at every node); 0 for a single point */
static void model_scales(run_ctx *rc)
{
  const model *m = rc->m;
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

/* The assembled blocks, the coarse space and AMG, where some step uses them (*need_two: the
 * coarse space). On a failure the caller returns at once (the element context destroyed). */
static int run_spaces(run_ctx *rc, int *need_two_out)
{
  const model *m = rc->m;
  decomp *d = rc->d;
  int need_amg = 0, need_two = 0, need_lb = 0;
  for (int s = 0; s < m->nstep; s++) {
    const solver_opts so = solver_step_opts(m, s, rc->o);
    need_amg |= so.precond == PRECOND_AMG;
    need_two |= so.precond == PRECOND_TWOLEVEL;
    need_lb |= so.product == PRODUCT_ASSEMBLED;
  }
  *need_two_out = need_two;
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
    if (ce) return ce;
    rc->cs_stale = 1;
    rc->cs_ref_its = -1;
  }
  if (need_amg) {
    timing_start(PH_COMM_SETUP);
    int ae = amg_create(rc->comm, d, &rc->amg);
    timing_stop(PH_COMM_SETUP);
    if (ae) return ae;
  }
  return PS_OK;
}

/* The run's vectors; the lumped mass and damping, the initial velocities, the frames' cells. */
static void run_vectors(run_ctx *rc, int need_two)
{
  const model *m = rc->m;
  decomp *d = rc->d;
  lidx nl = rc->nl, n = rc->n;
  rc->u0 = vec(nl); rc->v0 = vec(nl); rc->a0 = vec(nl);
  rc->u1 = vec(nl); rc->v1 = vec(nl); rc->a1 = vec(nl);
  rc->F = vec(nl); rc->xl = vec(nl); rc->yl = vec(nl);
  rc->G = vec(n); rc->du = vec(n); rc->Q0 = vec(n); rc->Pn = vec(n); rc->Dg = vec(n);
  rc->gwork = vec(n); rc->fixval = vec(n);
  rc->sum_b = vec(nl); rc->sum_x = vec(nl); rc->sum_Dg = vec(nl); rc->sum9 = vec(3 * nl);
  rc->sum_fixed = ps_calloc((size_t)nl + 1, 1);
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
}

/* The output directory, the increment and energy logs (rank 0) and the energy balance's
 * vectors (every rank, when rank 0 writes it). Collective. */
static int run_outputs_open(run_ctx *rc)
{
  const model *m = rc->m;
  const solver_opts_run *o = rc->o;
  int err = 0;
  int want_out = 0;
  for (int s = 0; s < m->nstep; s++)
    want_out |= m->steps[s].output_freq > 0 || m->output_freq > 0 || m->steps[s].output_interval > 0 || m->output_interval > 0;
  for (int s = 0; s < m->nstep; s++) want_out |= m->steps[s].nprint + m->nprint > 0;
  want_out |= o->checkpoint_every > 0;
  if (want_out && (err = mkdir_p_all(rc, o->outdir)) != 0) return err;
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
  err = csvlog_check(rc->comm, logs, 2);
  {   /* every rank keeps the balance when rank 0 writes it */
    int on = rc->energy_log != NULL;
    MPI_Bcast(&on, 1, MPI_INT, 0, rc->comm);
    if (on) { rc->en_R = vec(rc->n); rc->en_P = vec(rc->n); rc->en_D = vec(rc->n); rc->en_Pe = vec(rc->nl); }
  }
  timing_stop(PH_IO);
  return err;
}

/* --restart: the state, counters and output positions of the checkpoint */
static int run_restart(run_ctx *rc, ckpt_meta *rs, solver_summary *sum)
{
  real *ft = NULL;
  int writer = 0;
  timing_start(PH_IO);
  int err = checkpoint_read(rc->comm, rc->o->restart, rc->m, rc->d, rs, &ft, rc->u0, rc->v0, rc->a0, rc->Q0, &writer);
  if (!err && writer != rc->d->nranks && rc->rank == 0 && !rc->o->quiet)
    printf("restart:   %s was written by %d rank%s, resumed on %d: the run goes on to the solver's tolerance, "
           "not bit for bit\n", rc->o->restart, writer, writer == 1 ? "" : "s", rc->d->nranks);
  timing_stop(PH_IO);
  if (err) return err;
  rc->frame = rc->nframe_cap = rs->nframe;
  rc->frame_times = ft;
  sum->increments = rc->inc_global = rs->total_inc; sum->newton = rs->newton; sum->gmres = rs->gmres; sum->cutbacks = rs->cutbacks;
  return PS_OK;
}

static void run_free(run_ctx *rc)
{
  for (int k = 0; k < rc->ngrav; k++) free(rc->Gv[k]);
  free(rc->Gv); free(rc->gamp); free(rc->cl_dof); free(rc->cl_val); free(rc->cl_amp);
  free(rc->u0); free(rc->v0); free(rc->a0); free(rc->u1); free(rc->v1); free(rc->a1);
  free(rc->F); free(rc->xl); free(rc->yl); free(rc->G); free(rc->du); free(rc->Q0); free(rc->Pn);
  free(rc->Dg); ebe_precond_free(&rc->pc); free(rc->gwork); free(rc->fixval);
  free(rc->sum_b); free(rc->sum_x); free(rc->sum_Dg); free(rc->sum9); free(rc->sum_fixed); free(rc->fixed); free(rc->M); free(rc->C);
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

  absurd_free(rc);
  ebe_destroy(&rc->e);
}

/* ---------- one step ---------- */

/* The state of the step being run and of its increment being attempted. */
typedef struct {
  int s;                       /* the step (deck index) */
  const step *st;
  real time_total;             /* the total time of the steps before it */
  int ofreq;                   /* frames every ofreq increments (0: none by count) */
  real oiv;                    /* frames every oiv of step time (0: none by time) */
  real dt_lo, dt_hi, dt_max;   /* the increment's bounds; DIRECT's or the automatic maximum */
  int autodyn;                 /* automatic dynamic increments */
  real err_tol;                /* ERROR TOL of the local error estimate */
  int newton_target;           /* NEWTON TARGET of automatic increments */
  real t, T, dt;               /* step time, step total, the next increment */
  long long inc;               /* increments accepted in the step */
  int easy;                    /* fixed: easy increments in a row; automatic: the last cut's Newton count */
  real frame_next;             /* the next frame's step time (oiv > 0) */
  real h, h_plan, est;         /* the increment attempted, the one planned, its error ratio */
  int cut, rejected;           /* its cut-backs and its rejections for accuracy */
} step_run;

/* The step's loads, BCs, preconditioner and kind; the consistent mass's check. Collective. */
static int step_open_physics(run_ctx *rc, const step_run *sr)
{
  const step *st = sr->st;
  const int s = sr->s;
  step_setup(rc, s);
  rc->dynamic = st->kind == STEP_DYNAMIC;
  /* BETA damping acts in dynamic steps */
  rc->rate = comm_allreduce_int_max(rc->t, ebe_set_rate(rc->e, rc->dynamic)) && rc->dynamic;
  rc->alpha = rc->dynamic ? st->alpha : 0.0;
  rc->consistent = rc->dynamic && rc->so.mass == MASS_CONSISTENT;
  if (rc->consistent && !rc->zl) { rc->zl = vec(2 * rc->nl); rc->ml = vec(rc->nl); }
  /* the reader has checked every element's reference, so this is a safeguard; collective */
  if (comm_allreduce_int_max(rc->t, ebe_set_mass(rc->e, rc->consistent, 0.0, 0.0) != KERN_OK))
    return ps_error(PS_EINPUT, "step %d: an element's consistent mass matrix is degenerate", s + 1);
  rc->mass_ca = 0.0;
  return PS_OK;
}

/* The step's frame schedule, its histories (resumed from a checkpoint's positions), the
 * first frame of the run, the reaction forces' vector. Collective. */
static int step_open_outputs(run_ctx *rc, step_run *sr, int resuming, const ckpt_meta *rs)
{
  const model *m = rc->m;
  const step *st = sr->st;
  const solver_opts_run *o = rc->o;
  int err = 0;
  int ofreq = st->output_freq ? st->output_freq : m->output_freq;
  if (st->output_interval > 0) ofreq = 0;   /* the step's TIME INTERVAL overrides a model FREQUENCY */
  const real oiv = ofreq > 0 ? 0.0 : (st->output_interval > 0 ? st->output_interval : m->output_interval);
  sr->ofreq = ofreq; sr->oiv = oiv;
  /* history: model-level and step-level requests */
  int np = st->nprint + m->nprint;
  node_print *pr = ps_malloc((size_t)(np + 1) * sizeof *pr);
  if (m->nprint) memcpy(pr, m->prints, (size_t)m->nprint * sizeof *pr);
  if (st->nprint) memcpy(pr + m->nprint, st->prints, (size_t)st->nprint * sizeof *pr);
  timing_start(PH_IO);
  if (resuming && rc->rank == 0) err = history_resume(m, o->outdir, rs, sr->time_total + rs->t);
  if (!err && resuming && rc->rank == 0) err = vtk_prune_pieces(o->outdir, rs->nframe, rc->d->nranks);
  MPI_Bcast(&err, 1, MPI_INT, 0, rc->comm);
  if (!err && np > CKPT_MAX_HIST && o->checkpoint_every > 0)
    err = ps_error(PS_EINPUT, "checkpoints keep at most %d *NODE PRINT files per step; this step has %d",
                   CKPT_MAX_HIST, np);
  if (!err) err = history_open(rc->comm, m, rc->d, pr, np, o->outdir, sr->s > 0 || resuming, &rc->hist);
  free(pr);
  if (!err && (ofreq > 0 || oiv > 0) && rc->frame == 0) err = write_frame(rc, sr->time_total);
  free(rc->rf);
  rc->rf = !err && history_wants_rf(&rc->hist) ? vec(rc->n) : NULL;
  timing_stop(PH_IO);
  return err;
}

/* The step's increment rule and its start (a resumed step's from the checkpoint), the
 * energy balance's start, the histories' schedule. */
static void step_open_increments(run_ctx *rc, step_run *sr, int resuming, const ckpt_meta *rs)
{
  const step *st = sr->st;
  /* Increments. DIRECT: the deck's increment, halved on a Newton failure and grown back to
   * it after easy increments (static: up to the step time, Abaqus's default maximum). Without
   * DIRECT, dynamic steps are automatic: the local error estimate sets each increment within
   * [dt_min, dt_max], a Newton failure cuts it to a quarter, and increments land on the
   * TIME INTERVAL output times (docs/THEORY.md "Automatic increments"). Static steps
   * without DIRECT keep the easy-increment doubling, bounded by dt_min and dt_max. */
  step_dt_bounds(st, &sr->dt_lo, &sr->dt_hi);
  sr->autodyn = rc->dynamic && !st->direct;
  sr->err_tol = st->err_tol > 0 ? st->err_tol : STEP_ERROR_TOL_DEFAULT;
  sr->newton_target = st->newton_target > 0 ? st->newton_target : STEP_NEWTON_TARGET_DEFAULT;
  rc->corr_tol = sr->autodyn ? NEWTON_CORRECTION_FRACTION * sr->err_tol : 0.0;
  sr->t = 0; sr->T = st->total; sr->dt = st->dt;
  sr->dt_max = st->direct ? st->dt : sr->dt_hi;
  sr->inc = 0;
  sr->easy = 0;
  if (resuming) {
    sr->t = rs->t; sr->inc = rs->inc; sr->dt = rs->dt; sr->easy = rs->easy;
    comm_localize(rc->t, rc->u0, 3);
    comm_localize(rc->t, rc->v0, 3);
  }
  sr->frame_next = history_next_time(sr->t, sr->oiv);
  timing_start(PH_IO);
  energy_start(rc);
  timing_stop(PH_IO);
  history_schedule(&rc->hist, sr->t);
}

/* Open step sr->s (resuming: at the checkpoint rs). Collective. */
static int step_open(run_ctx *rc, step_run *sr, int resuming, const ckpt_meta *rs)
{
  int err = step_open_physics(rc, sr);
  if (err) return err;
  err = step_open_outputs(rc, sr, resuming, rs);
  if (err) return err;
  /* the new step's loads apply from its start: Q0 and a0 from them (a resumed step has
   * them from the checkpoint) */
  if (rc->dynamic && !resuming) initial_acceleration(rc, 0.0, 1.0);
  step_open_increments(rc, sr, resuming, rs);
  return PS_OK;
}

/* ---------- one increment ---------- */

/* The increment to try: the next one, up to the step's end; automatic increments land on
 * the next output time. */
static void increment_plan(run_ctx *rc, step_run *sr)
{
  real h = fmin(sr->dt, sr->T - sr->t);
  sr->h_plan = h;
  if (sr->autodyn) {
    /* land on the next output time or the step's end; one that the increment would miss by
     * under a quarter of it is reached by this increment (stretched up to 1.25 h), so that
     * no sliver of an increment is left for the next one (a 3e-6 s remainder failed Newton
     * at NEWTON TOL 1e-10 on t425's oscillator) */
    const real tn = fmin(fmin(sr->frame_next, history_next(&rc->hist)), sr->T);
    if (sr->t + h > tn - 0.25 * h) h = tn - sr->t;
  }
  sr->h = h;
}

/* Newton for the increment h from t, the outcome agreed by every rank. Collective. */
static int increment_solve(run_ctx *rc, const step_run *sr)
{
  const real h = sr->h, t = sr->t;
  rc->hp = hht_params_make(rc->alpha, h);
  rc->cv = rc->hp.cv;
  if (rc->consistent) {
    /* the element matrices carry dM / (beta h^2): kept ones are stale once h changes */
    if (rc->hp.ca != rc->mass_ca) rc->kept_ok = 0;
    rc->mass_ca = rc->hp.ca;
    ebe_set_mass(rc->e, 1, rc->hp.ca, (1.0 + rc->alpha) * rc->hp.cv);
  }
  real ramp = rc->dynamic ? 1.0 : (t + h) / sr->T;
  int r = newton(rc, t + h, ramp);
  timing_start(PH_CONVERGENCE);
  r = comm_allreduce_int_max(rc->t, r);
  timing_stop(PH_CONVERGENCE);
  return r;
}

/* the local error estimate, against the increment (or the model's scale at rest). Collective. */
static real increment_error_ratio(run_ctx *rc, const step_run *sr)
{
  const lidx n = rc->n;
  timing_start(PH_CONVERGENCE);
  real e2 = hht_local_error2(&rc->hp, n, rc->a0, rc->a1, rc->fixed);
  for (lidx i = 0; i < n; i++) rc->gwork[i] = rc->fixed[i] ? 0.0 : rc->u1[i] - rc->u0[i];
  real d2 = dot_local(rc->gwork, rc->gwork, n);
  real red[2] = {e2, d2};
  timing_start(PH_GMRES_REDUCE);
  comm_allreduce_sum(rc->t, red, 2);
  timing_stop(PH_GMRES_REDUCE);
  timing_stop(PH_CONVERGENCE);
  return sqrt(red[0]) / (sr->err_tol * fmax(sqrt(red[1]), rc->disp_floor));
}

/* Attempt the planned increment until it converges (and, automatic, passes the error test):
 * rejected for accuracy, it is redone with the controller's increment; failed, it is cut
 * back. INC_OK, or why it failed after the last cut-back or rejection. Collective. */
static int increment_attempt(run_ctx *rc, step_run *sr, solver_summary *sum)
{
  const step *st = sr->st;
  const int s = sr->s;
  int absurd_seen = 0, r;
  sr->cut = 0; sr->rejected = 0;
  sr->est = 0;
  for (;;) {
    r = increment_solve(rc, sr);
    if (r == INC_OK && sr->autodyn) {
      sr->est = increment_error_ratio(rc, sr);
      if (sr->est > 1.0) {
        inc_log_row(rc, s, sr->inc + 1, sr->t + sr->h, sr->h, sr->est, "rejected");
        if (sr->h <= sr->dt_lo * (1 + 1e-9)) { r = INC_ERROR; break; }
        /* rejected for accuracy: redo with the controller's increment (no trace in the outputs) */
        sr->rejected++;
        timing_count(CNT_REJECTED, 1);
        rc->kept_ok = 0;
        sr->h = fmax(sr->dt_lo, sr->h * hht_dt_factor(sr->est, rc->newton_its_inc, rc->so.max_iter, sr->newton_target, 1));
        if (sr->rejected > 20) { r = INC_ERROR; break; }
        continue;
      }
    }
    if (r == INC_OK) break;
    inc_log_row(rc, s, sr->inc + 1, sr->t + sr->h, sr->h, 0.0, "cut-back");
    /* once an attempt was absurd, that is the reason the cut-backs end with */
    absurd_seen |= r == INC_ABSURD;
    if (absurd_seen) r = INC_ABSURD;
    if (sr->cut >= rc->o->max_cutbacks) break;
    if (!st->direct && sr->h <= sr->dt_lo * (1 + 1e-9)) break;   /* at the minimum increment */
    sr->cut++;
    rc->kept_ok = 0;
    sum->cutbacks++;
    timing_count(CNT_CUTBACKS, 1);
    sr->h *= sr->autodyn ? HHT_DT_SHRINK : 0.5;
    if (!st->direct) sr->h = fmax(sr->dt_lo, sr->h);
    sr->easy = 0;
  }
  return r;
}

/* A checkpoint's metadata at the step's last accepted increment (its history positions
 * from rank 0). */
static void checkpoint_meta(const run_ctx *rc, const step_run *sr, const solver_summary *sum, ckpt_meta *cm)
{
  *cm = (ckpt_meta){sr->s, sr->inc, sr->t, sr->dt, sr->easy, sum->increments, sum->newton, sum->gmres,
                    sum->cutbacks, rc->frame, rc->hist.n, {0}};
  if (rc->rank == 0) history_offsets(&rc->hist, cm->hist_bytes, CKPT_MAX_HIST);
}

/* The increment failed for good (reason r): the last converged state is u0, v0, a0: write it
 * for a look and a restart, and say why in sum. Returns PS_ENUMERIC. Collective. */
static int increment_failed(run_ctx *rc, const step_run *sr, solver_summary *sum, int r)
{
  const solver_opts_run *o = rc->o;
  char where[1200] = "";
  ckpt_meta cm;
  checkpoint_meta(rc, sr, sum, &cm);
  int e2 = mkdir_p_all(rc, o->outdir);
  if (!e2) e2 = checkpoint_write(rc->comm, o->outdir, rc->m, rc->d, &cm, rc->frame_times, rc->u0, rc->v0, rc->a0,
                                 rc->Q0, where, sizeof where);
  if (!e2 && (sr->ofreq > 0 || sr->oiv > 0)) e2 = write_frame(rc, sr->time_total + sr->t);
  sum->failed_step = sr->s;
  snprintf(sum->reason, sizeof sum->reason,
           "step %d at t=%.6g: %s after %d cut-backs (increment %.3g); last converged state %s%s",
           sr->s + 1, sr->time_total + sr->t, r == INC_ABSURD && rc->absurd_why[0] ? rc->absurd_why : inc_reason[r], sr->cut, sr->h,
           e2 ? "could not be written" : "written to ",
           e2 ? "" : where);
  return ps_error(PS_ENUMERIC, "%s", sum->reason);
}

/* accept: Q0 of the new state, the energy balance, the state taken, the counters */
static void increment_accept(run_ctx *rc, step_run *sr, solver_summary *sum)
{
  const lidx n = rc->n, nl = rc->nl;
  timing_start(PH_NEWMARK);
  const real w = 1.0 + rc->alpha;
  for (lidx i = 0; i < n; i++) rc->Q0[i] = rc->F[i] / w - rc->Pn[i];
  timing_stop(PH_NEWMARK);
  timing_start(PH_IO);
  energy_accept(rc, sr->time_total + sr->t + sr->h);
  timing_stop(PH_IO);
  timing_start(PH_NEWMARK);
  memcpy(rc->u0, rc->u1, (size_t)nl * sizeof(real));
  if (rc->dynamic) {
    memcpy(rc->v0, rc->v1, (size_t)nl * sizeof(real));
    memcpy(rc->a0, rc->a1, (size_t)nl * sizeof(real));
  }
  timing_stop(PH_NEWMARK);
  inc_log_row(rc, sr->s, sr->inc + 1, sr->t + sr->h, sr->h, sr->est, "accepted");
  sr->t += sr->h; sr->inc++;
  sum->increments++;
  rc->inc_global = sum->increments;
  sum->newton += rc->newton_its_inc;
  sum->gmres += rc->gmres_its_inc;
  sum->final_residual = rc->last_res;
  timing_count(CNT_STEPS, 1);
}

/* The next increment after the accepted one. */
static void increment_next_size(const run_ctx *rc, step_run *sr)
{
  const real h = sr->h;
  if (sr->autodyn) {
    /* NEWTON TARGET: an increment of more Newton iterations than the target makes the next
     * one smaller, unless the last such cut gave this same count or one more (a count that
     * smaller increments do not lower, such as the airbag's 4-5 from its predictor: the
     * increment is then held, not cut again, or a count flickering between k and k + 1 would
     * cut it on every change, down to dt_min). easy holds the count of that last cut here (0:
     * none; checkpointed, so that a restart takes the same increments). */
    const int nw = rc->newton_its_inc;
    int hold = 0;   /* held: no Newton bound and, as after a cut, no growth */
    if (nw <= sr->newton_target) sr->easy = 0;
    else if (sr->easy > 0 && nw >= sr->easy && nw <= sr->easy + 1) hold = 1;
    else sr->easy = nw;
    const real f = hht_dt_factor(sr->est, nw, rc->so.max_iter, hold ? 0 : sr->newton_target, sr->cut > 0 || hold);
    real next = h * f;
    if (h < sr->h_plan && sr->cut == 0 && sr->rejected == 0) next = fmax(next, sr->h_plan * fmin(f, 1.0));   /* clipped to land on an output time */
    sr->dt = fmin(sr->dt_hi, fmax(sr->dt_lo, next));
  } else {
    /* grow back after easy increments. easy: converged without a cut and with a quarter of
     * the iteration budget to spare (a fast transient like the airbag needs ~14 of 20 at
     * every increment: a stricter rule would leave it at the cut increment for good); one
     * iteration always counts, or MAX ITER=1 would never grow back */
    if (sr->cut == 0 && (4 * rc->newton_its_inc <= 3 * rc->so.max_iter || rc->newton_its_inc <= 1)) sr->easy++; else sr->easy = 0;
    if (sr->cut > 0) sr->dt = h;
    else if (sr->easy >= 3 && sr->dt < sr->dt_max) { sr->dt = fmin(2 * sr->dt, sr->dt_max); sr->easy = 0; }
  }
}

/* The accepted increment's histories (with the reaction forces), the logs' check and the
 * frame that is due. Collective. */
static int increment_outputs(run_ctx *rc, step_run *sr)
{
  timing_start(PH_IO);
  /* the last increment of a step is always printed: with cut-backs the increment count
   * need not be a multiple of the frequency, and the final state must be there */
  const int last = sr->t >= sr->T * (1 - 1e-12);
  if (rc->rf) reaction_forces(rc);
  int err = history_write(rc->comm, rc->m, &rc->hist, (int)sr->inc, sr->t, sr->time_total + sr->t, rc->u0, rc->rf, last);
  csvlog *logs[2] = {rc->inc_log, rc->energy_log};
  if (!err) err = csvlog_check(rc->comm, logs, 2);
  const int frame_due = sr->ofreq > 0 ? sr->inc % sr->ofreq == 0 : sr->oiv > 0 && sr->t >= sr->frame_next - 1e-9 * sr->oiv;
  if (sr->oiv > 0 && frame_due) sr->frame_next = history_next_time(sr->t, sr->oiv);
  if (!err && frame_due) {
    comm_localize(rc->t, rc->v0, 3);
    err = write_frame(rc, sr->time_total + sr->t);
  }
  timing_stop(PH_IO);
  return err;
}

/* --checkpoint-every: the accepted state written; the run goes on as a restart from it
 * would. Collective. */
static int increment_checkpoint(run_ctx *rc, const step_run *sr, const solver_summary *sum)
{
  ckpt_meta cm;
  checkpoint_meta(rc, sr, sum, &cm);
  timing_start(PH_IO);
  int err = checkpoint_write(rc->comm, rc->o->outdir, rc->m, rc->d, &cm, rc->frame_times, rc->u0, rc->v0, rc->a0,
                             rc->Q0, NULL, 0);
  timing_stop(PH_IO);
  /* a restart builds its AMG hierarchy afresh: so does the run that goes on, so both
   * continue with the same bits */
  rc->cs_stale = 1;   /* likewise the coarse space */
  rc->lm_mu = 0;      /* and the Newton damping, which the checkpoint does not hold */
  rc->kept_ok = 0;    /* and the stored matrices */
  if (rc->fell_back) precond_select(rc, sr->s);   /* and block Jacobi, the step's default */
  if (rc->amg) {
    amg_destroy(&rc->amg);
    if (!err) err = amg_create(rc->comm, rc->d, &rc->amg);
    rc->last_its = -1;
  }
  return err;
}

/* One increment of the step: planned, attempted, accepted (or the step failed), the next
 * one sized, outputs, checkpoint, progress. Collective. */
static int increment_run(run_ctx *rc, step_run *sr, solver_summary *sum, double wall0, long long kill_after)
{
  const solver_opts_run *o = rc->o;
  increment_plan(rc, sr);
  int r = increment_attempt(rc, sr, sum);
  if (r != INC_OK) return increment_failed(rc, sr, sum, r);
  increment_accept(rc, sr, sum);
  increment_next_size(rc, sr);
  int err = increment_outputs(rc, sr);
  if (!err && o->checkpoint_every > 0 && sum->increments % o->checkpoint_every == 0)
    err = increment_checkpoint(rc, sr, sum);
  if (o->progress && rc->rank == 0) progress_line(rc, sr->s, sr->inc, sr->t, sr->T, sr->h, wall0);
  if (sum->increments == kill_after) raise(SIGKILL);
  return err;
}

/* ---------- the run ---------- */

/* Every step from the first (or the checkpoint's, resuming: rs) to the last. Collective. */
static int run_steps(run_ctx *rc, int resuming, const ckpt_meta *rs, solver_summary *sum)
{
  const model *m = rc->m;
  const long long kill_after = env()->kill_after;  /* test hook: SIGKILL after N increments */
  struct timespec ts0;
  clock_gettime(CLOCK_MONOTONIC, &ts0);
  double wall0 = ts0.tv_sec + 1e-9 * ts0.tv_nsec;
  const int s0 = resuming ? rs->step : 0;
  real time_total = 0;
  for (int s = 0; s < s0; s++) time_total += m->steps[s].total;
  int err = 0;
  for (int s = s0; s < m->nstep && !err; s++) {
    step_run sr = {0};
    sr.s = s; sr.st = &m->steps[s]; sr.time_total = time_total;
    if ((err = step_open(rc, &sr, resuming, rs)) != 0) break;
    resuming = 0;
    while (sr.t < sr.T * (1 - 1e-12) && !err) err = increment_run(rc, &sr, sum, wall0, kill_after);
    history_close(&rc->hist);
    time_total += sr.T;
  }
  if (rc->o->progress == 1 && rc->rank == 0) fprintf(stderr, "\n");
  return err;
}

int solver_run(MPI_Comm comm, const model *m, decomp *d, const solver_opts_run *o, solver_summary *sum)
{
  run_ctx rcs = {0}, *rc = &rcs;
  rc->comm = comm; rc->m = m; rc->d = d; rc->o = o; rc->t = d->trace; rc->rank = d->rank;
  rc->n = 3 * d->nown; rc->nl = 3 * d->nloc;
  memset(sum, 0, sizeof *sum);
  sum->failed_step = -1;
  timing_start(PH_SETUP);
  ebe_create(d, &rc->e);
  rc->last_its = -1;
  rc->trace_newton = env()->trace_newton;
  model_scales(rc);
  absurd_setup(rc);
  timing_stop(PH_SETUP);
  rc->inject_rank = env()->inject_rank;
  rc->inject_inc = env()->inject_inc;
  int need_two = 0;
  int err = run_spaces(rc, &need_two);
  if (err) { run_free(rc); return err; }   /* the spaces made before the failing one, too */
  run_vectors(rc, need_two);
  err = run_outputs_open(rc);
  if (!err) {
    ckpt_meta rs;
    memset(&rs, 0, sizeof rs);
    if (o->restart) err = run_restart(rc, &rs, sum);
    if (!err) err = run_steps(rc, o->restart != NULL, &rs, sum);
  }
  sum->elem_evals = timing_counter(CNT_ELEM_EVALS);
  run_free(rc);
  return err;
}

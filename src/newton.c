/* newton.c: one increment's Newton solve (newton) and the step's preconditioner choice.
 * Each iteration evaluates the residual (forces only when it is likely the last), tests
 * convergence, backtracks a step that multiplied the residual, and otherwise solves
 * K_eff du = -G with GMRES to the Eisenstat-Walker forcing term; block Jacobi that stalls
 * gives way to AMG. */
#include "run_ctx.h"
#include "gmres.h"
#include "cg.h"
#include "env.h"
#include "timing.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---------- the step's preconditioner ---------- */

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

/* Step s's solver options; with the preconditioner not chosen (deck, CLI), block Jacobi may
 * give way to AMG for the rest of the step (precond_fallback). */
void precond_select(run_ctx *rc, int s)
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
  const char *method = rc->so.krylov == KRYLOV_CG ? "CG" : "GMRES";
  solver_opts_run amg_o = *rc->o;
  amg_o.precond = PRECOND_AMG;
  rc->so = solver_step_opts(rc->m, rc->step_of_so, &amg_o);
  rc->precond_auto = 0;
  rc->fell_back = 1;
  rc->last_its = -1;
  rc->kept_ok = 0;
  element_pass_config(rc);
  if (rc->rank == 0 && !rc->o->quiet)
    fprintf(stderr, "parasol: note: at t=%.6g block Jacobi left %s at its cap of %d iterations: "
                    "AMG for the rest of the step (PRECONDITIONER=BJACOBI keeps block Jacobi)\n",
            t, method, cap);
  return PS_OK;
}

/* ---------- one Newton solve for the increment t0 -> t0+dt ---------- */

/* What one pass of the loop leaves for the next: go on to the next iteration, or evaluate
 * the same iterate again (k stays). Besides these the steps return an INC_* outcome. */
enum { NEWTON_NEXT = -1, NEWTON_AGAIN = -2 };

/* The state of one Newton solve across its iterations. */
typedef struct {
  real tol, ctol;              /* NEWTON TOL; the correction test's tolerance */
  int keep, settled;           /* TANGENT=KEPT or AUTO; and the last increment took one Newton solve */
  real ref, dun, incn;         /* reference force; |du| of the last correction; |u1 - u0| */
  real prev_rel, step_frac;    /* the last relative residual; the backtracked fraction of du */
  int lazy;                    /* 1: this evaluation is forces only; 2: the same iterate again with its matrices */
  int backtracks, trial, after_trial, polished;
} newton_state;

/* The loads at t1 and the predictor; the tolerances and counters of the solve. */
static void newton_begin(run_ctx *rc, newton_state *ns, real t1, real ramp)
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
  ns->ref = 0; ns->dun = 0; ns->incn = 0;
  ns->tol = rc->so.newton_tol;
  /* the correction test's tolerance: NEWTON TOL, or in an automatic dynamic increment the
   * looser of it and NEWTON_CORRECTION_FRACTION x ERROR TOL (rc->corr_tol, set per step) */
  ns->ctol = fmax(ns->tol, rc->corr_tol);
  /* TANGENT=KEPT, AUTO: the last increment took one Newton solve (a settled structure, whose
   * predictor is likely within a few tolerances): the predictor's residual comes first,
   * alone, and the last matrices may solve for its correction (below) */
  ns->keep = rc->so.tangent == TANGENT_KEPT || rc->so.tangent == TANGENT_AUTO;
  ns->settled = ns->keep && rc->kept_ok && rc->newton_its_inc == 1;
  rc->newton_its_inc = 0;
  rc->gmres_its_inc = 0;
  ns->prev_rel = HUGE_VAL; ns->step_frac = 1.0;
  ns->lazy = 0; ns->backtracks = 0; ns->trial = 0; ns->after_trial = 0; ns->polished = 0;
}

/* The residual at the iterate (its element matrices unless this pass is the lazy one), its
 * norm rn and, at the predictor, the reference force. NEWTON_NEXT or the failure. */
static int newton_evaluate(run_ctx *rc, newton_state *ns, int k, real *rn_out)
{
  const lidx n = rc->n;
  /* Close to convergence (the last relative residual within 100 tol) the next
   * evaluation is likely the last: compute forces only, and the element matrices only
   * if another iteration is needed. */
  /* A halved step's trial, too, is evaluated forces only: most are rejected again, and the
   * one that is taken gets its matrices next (the same iterate, lazy == 2), so the matrices
   * are those of the same states as before, one matrix pass per halving saved. */
  if (ns->lazy) ns->lazy = 2;   /* after_trial stays: this pass may re-evaluate a taken trial with its matrices */
  else {
    const int near = (k > 0 && ns->prev_rel <= 1e2 * ns->tol) || (k == 0 && ns->settled);
    ns->lazy = ns->trial || near;
    ns->after_trial = ns->trial && !near;
  }
  ns->trial = 0;
  if (ns->lazy != 1) rc->kept_ok = 0;   /* the stored matrices are about to change */
  timing_start(PH_MATRICES);
  int st = residual(rc, ns->lazy != 1);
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
    ns->ref = fmax(rn, fmax(pn, (rc->dynamic ? 1.0 + rc->alpha : 1.0) * sqrt(es)));
    if (ns->ref == 0) ns->ref = 1;
  } else {
    for (lidx i = 0; i < n; i++) rc->gwork[i] = rc->u1[i] - rc->u0[i];
    ns->incn = norm2(rc, rc->gwork);
  }
  timing_stop(PH_CONVERGENCE);
  *rn_out = rn;
  if (!isfinite(rn)) return INC_NONFINITE;
  rc->last_res = rn / ns->ref;
  if (rc->trace_newton && rc->rank == 0) {
    long sc[3], ch = ebe_state_changes(rc->e, sc);
    fprintf(stderr, "  newton %d: |G|/ref %.3e  |du| %.3e  |u1-u0| %.3e  states (rank 0): %ld changed, %ld wrinkled, %ld slack, %ld slack cables\n",
            k, rn / ns->ref, ns->dun, ns->incn, ch, sc[0], sc[1], sc[2]);
  }
  return NEWTON_NEXT;
}

/* The convergence test of iterate k with residual norm rn. */
static int newton_converged(const run_ctx *rc, const newton_state *ns, int k, real rn)
{
  const real tol = ns->tol, ref = ns->ref, dun = ns->dun;
  /* the correction is measured against the increment, or against 1e-3 of the model's
   * size when the increment is smaller than that (a structure at rest: a bag that has
   * settled would otherwise need |du| <= tol |u1 - u0| -> 0 and fail, docs/THEORY.md) */
  /* A residual 1e-3 below the tolerance is accepted with a looser correction test
   * (sqrt(tol)), or without one when the last step cut the residual a millionfold (a
   * linear problem solved in one iteration), never on ref alone: ref holds the predictor's
   * residual, and an absurd predictor (a huge increment) makes any residual look small
   * (the airbag at dt = 1000 s was accepted 3e6 m away while the last correction was half
   * the increment). */
  const real dscale = fmax(ns->incn, rc->disp_floor);
  return rn <= 1e-300 ||
         (rn <= 1e-3 * tol * ref && (k == 0 || dun <= sqrt(tol) * dscale || rn <= 1e-6 * ns->prev_rel * ref)) ||
         (k > 0 && rn <= tol * ref && dun <= ns->ctol * dscale);
}

/* Backtracking: a Newton step that multiplied the residual (a flat membrane's first
 * step overshoots by orders of magnitude) is halved, up to 6 times, until the
 * residual is below what it was. Also when this evaluation was the lazy, forces-only
 * one (lazy == 1): a step from within 100 tol can blow the residual up 100x (G12's
 * stalled increments, t423); the trial is then decided afresh (lazy again if the last
 * residual was small: forces only). Not on
 * lazy == 2, the same iterate again with its matrices, already tested.
 * Returns 1 when the step was halved (the trial is evaluated next, k unchanged); otherwise
 * the step is taken: the Newton damping relaxes and the step fraction is whole again. */
static int newton_backtrack(run_ctx *rc, newton_state *ns, int k, real rn)
{
  const lidx n = rc->n;
  if (k > 0 && rn > 2.0 * ns->prev_rel * ns->ref && ns->backtracks < 6 && ns->lazy != 2) {
    ns->lazy = 0;
    ns->trial = 1;
    if (ns->backtracks == 0 && rc->so.globalization == GLOB_LM && rc->dynamic) rc->lm_mu = fmax(1.0, 4.0 * rc->lm_mu);
    ns->backtracks++;
    ns->step_frac *= 0.5;
    timing_start(PH_NEWMARK);
    for (lidx i = 0; i < n; i++) rc->u1[i] -= ns->step_frac * rc->du[i];
    kinematics(rc);
    timing_stop(PH_NEWMARK);
    return 1;
  }
  if (ns->backtracks == 0 && rc->lm_mu > 0 && !ns->after_trial) {   /* an accepted step: less damping */
    rc->lm_mu *= 0.25;
    if (rc->lm_mu < 1e-3) rc->lm_mu = 0;
  }
  ns->step_frac = 1.0;
  ns->backtracks = 0;
  return 0;
}

/* TANGENT=KEPT: a correction from the matrices of the last solve where they serve as
 * well as fresh ones: the residual is already inside NEWTON TOL (only the correction
 * test is left, and any fair estimate of the error passes it), or the predictor of a
 * settled increment is within TANGENT_KEPT_BAND tolerances. Within the band but during
 * a transient (residual above tolerance after a solve) kept matrices stalled Newton on
 * the airbag (14 cut-backs with a band of 10 tol for every iteration): not used there
 * (docs/THEORY.md). TANGENT=AUTO: the same cases, and only where no Gauss point or cable
 * on any rank has changed state since those matrices were formed (a cable gone slack makes
 * the kept tangent stiffer than the current one, and the kept correction would understate
 * the error the test is meant to see). Collective under AUTO (one Allreduce), decided on
 * the same global values on every rank before it. */
static int newton_use_kept(run_ctx *rc, const newton_state *ns, int k, real rn)
{
  const real tol = ns->tol, ref = ns->ref;
  if (!(ns->lazy == 1 && ns->keep && rc->kept_ok &&
        (rn <= tol * ref || (k == 0 && rn <= TANGENT_KEPT_BAND * tol * ref))))
    return 0;
  if (rc->so.tangent != TANGENT_AUTO) return 1;
  timing_start(PH_CONVERGENCE);
  int changed = ebe_state_diff(rc->e, EBE_SNAP_MATRICES, 0, NULL) > 0;
  timing_start(PH_GMRES_REDUCE);
  changed = comm_allreduce_int_max(rc->t, changed);
  timing_stop(PH_GMRES_REDUCE);
  timing_stop(PH_CONVERGENCE);
  if (changed && rc->trace_newton && rc->rank == 0)
    fprintf(stderr, "    matrices: fresh (a state changed since the last ones were formed)\n");
  return !changed;
}

/* The matrix of the correction: the nodal diagonal (with the Levenberg-Marquardt weight),
 * the assembled blocks and AMG's matrix where they are used. PS_OK or INC_LINEAR. */
static int newton_matrix(run_ctx *rc, int kept)
{
  const lidx n = rc->n;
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
  return PS_OK;
}

/* The preconditioner of the correction (inside PH_GMRES): AMG's hierarchy when its reuse
 * rule asks for one (*fresh = 1), else block or point Jacobi and the two-level coarse space.
 * PS_OK or INC_LINEAR. */
static int newton_precond_setup(run_ctx *rc, int *fresh)
{
  *fresh = 0;   /* AMG: the hierarchy was built for this matrix */
  if (rc->so.precond == PRECOND_AMG) {
    if (amg_should_rebuild(rc->amg, rc->last_its)) {
      if (amg_setup(rc->amg) != PS_OK) return INC_LINEAR;
      *fresh = 1;
    }
  } else {
    const int two = rc->so.precond == PRECOND_TWOLEVEL;
    ebe_precond_setup(&rc->pc, two ? PRECOND_BJACOBI : rc->so.precond, rc->e, rc->t, rc->n, rc->Dg, rc->fixed);
    if (op_sum_mode(rc)) {   /* the solve runs in element mode: the ghosts' inverses too */
      timing_start(PH_GMRES_HALO);
      ebe_precond_localize(&rc->pc, rc->t);
      timing_stop(PH_GMRES_HALO);
    }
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
  return PS_OK;
}

/* linear tolerance: fixed, or the Eisenstat-Walker forcing term (hht.h) */
static real newton_forcing(run_ctx *rc, newton_state *ns, int k, real rn)
{
  const real tol = ns->tol, ref = ns->ref;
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
    if (k > 0 && rn <= tol * ref && ns->dun > 0 && ns->polished++ > 0) {
      const real target = ns->ctol * fmax(ns->incn, rc->disp_floor);
      eta = fmax(rc->so.gmres_tol, fmin(eta, 0.5 * target / ns->dun));
    }
    rc->eta_prev = eta;
  }
  rc->res_prev = rn;
  return eta;
}

/* The step's Krylov method on A x = b: GMRES, or CG (KRYLOV=CG); a CG breakdown (p^T A p
 * <= 0: K_eff not positive definite along p, or too far from symmetric for CG's recurrence)
 * is solved again from zero by GMRES, its CG iterations counted too. x = 0 on entry (go's
 * x0_zero). */
static void krylov_solve(run_ctx *rc, const gmres_op *op, const real *b, real *x, const gmres_opts *go,
                         gmres_result *gr)
{
  real *w = gmres_workspace(rc, op->n, go->restart);   /* >= cg_work_size(n): 4 of its m + 3 vectors */
  if (rc->so.krylov != KRYLOV_CG) {
    gmres_solve(op, b, x, go, w, gr);
    return;
  }
  cg_solve(op, b, x, go, w, gr);
  if (env()->cg_breakdown && gr->reason != GMRES_DIVERGED_NANORINF) gr->reason = GMRES_DIVERGED_BREAKDOWN;   /* test hook */
  if (gr->reason != GMRES_DIVERGED_BREAKDOWN) return;
  if (rc->trace_newton && rc->rank == 0)
    fprintf(stderr, "    cg: breakdown after %d iterations (|r|/|b| %.3e): GMRES for this solve\n", gr->iterations,
            gr->rnorm / fmax(gr->rnorm0, 1e-300));
  const int its = gr->iterations;
  timing_count(CNT_CG_BREAKDOWNS, 1);
  rc->gmres_its_inc += its;
  timing_count(CNT_GMRES, its);
  memset(x, 0, (size_t)op->n * sizeof(real));
  gmres_solve(op, b, x, go, w, gr);
}

/* The correction du of iterate k: K_eff du = -G by the Krylov method to the forcing term, the AMG
 * hierarchy rebuilt once for a lagged one that left GMRES at its cap, block Jacobi given up
 * for AMG where it did (NEWTON_AGAIN: the same iterate evaluated again). NEWTON_NEXT with du
 * solved, or the failure. */
static int newton_correction(run_ctx *rc, newton_state *ns, int k, real rn, int kept, real t1)
{
  const lidx n = rc->n;
  if (newton_matrix(rc, kept) != PS_OK) return INC_LINEAR;
  const int use_amg = rc->so.precond == PRECOND_AMG;
  timing_start(PH_GMRES);
  int fresh;
  if (newton_precond_setup(rc, &fresh) != PS_OK) { timing_stop(PH_GMRES); return INC_LINEAR; }
  for (lidx i = 0; i < n; i++) { rc->gwork[i] = -rc->G[i]; rc->du[i] = 0.0; }
  const real eta = newton_forcing(rc, ns, k, rn);
  gmres_op op = {n, op_apply,
                 use_amg ? op_precond_amg : rc->so.precond == PRECOND_TWOLEVEL ? op_precond_twolevel : op_precond,
                 op_dots, rc};
  /* du = 0 above; the Newton test is on the true nonlinear residual, so GMRES may stop on
   * its Givens estimate */
  gmres_opts go = {eta, 0.0, rc->so.restart, rc->so.max_gmres, 1, 1};
  gmres_result gr;
  if (op_sum_mode(rc)) {
    /* element mode, one exchange per product (run_ctx.h): the same du bits */
    op_sum_localize(rc, rc->gwork);
    memset(rc->sum_x, 0, (size_t)rc->nl * sizeof(real));
    op = (gmres_op){rc->nl, op_apply_sum, op_precond_sum, op_dots, rc};
    krylov_solve(rc, &op, rc->sum_b, rc->sum_x, &go, &gr);
    memcpy(rc->du, rc->sum_x, (size_t)n * sizeof(real));
  } else {
    krylov_solve(rc, &op, rc->gwork, rc->du, &go, &gr);
  }
  if (use_amg && !fresh && gr.reason == GMRES_DIVERGED_ITS) {
    /* a lagged hierarchy that left GMRES at its cap gives a poor Newton step: rebuild it
     * and solve again (the airbag's first 20 steps: 887 Newton iterations, 9 cut-backs and
     * 98 GMRES iterations per Newton iteration with the lagged solves kept, against 569, 4
     * and 17 rebuilding every time; docs/SOLVER.md) */
    rc->gmres_its_inc += gr.iterations;
    timing_count(CNT_GMRES, gr.iterations);
    if (amg_setup(rc->amg) != PS_OK) { timing_stop(PH_GMRES); return INC_LINEAR; }
    memset(rc->du, 0, (size_t)n * sizeof(real));
    krylov_solve(rc, &op, rc->gwork, rc->du, &go, &gr);
  }
  if (!use_amg && rc->precond_auto && gr.reason == GMRES_DIVERGED_ITS) {
    /* the default block Jacobi stalled (a prestressed flat disc of 3072 M3D4, the settled
     * G12 at large increments): AMG from here, on matrices stored for it (the pass that
     * scatters into the local blocks keeps none), the same iterate evaluated again */
    timing_stop(PH_GMRES);
    rc->gmres_its_inc += gr.iterations;
    timing_count(CNT_GMRES, gr.iterations);
    if (precond_fallback(rc, t1) != PS_OK) return INC_LINEAR;
    ns->lazy = 0;
    return NEWTON_AGAIN;
  }
  timing_stop(PH_GMRES);
  if (rc->trace_newton && rc->rank == 0)
    fprintf(stderr, "    %s: eta %.3e  %d iterations  %s  |r|/|b| %.3e%s\n",
            rc->so.krylov == KRYLOV_CG ? "cg" : "gmres", eta, gr.iterations,
            gmres_reason_name(gr.reason), gr.rnorm / fmax(gr.rnorm0, 1e-300), kept ? "  (kept matrices)" : "");
  rc->last_its = gr.reason == GMRES_CONVERGED ? gr.iterations : go.max_it;
  if (rc->cs && rc->cs_ref_its < 0) rc->cs_ref_its = rc->last_its;
  if (gr.reason == GMRES_DIVERGED_NANORINF) return INC_NONFINITE;
  rc->gmres_its_inc += gr.iterations;
  timing_count(CNT_GMRES, gr.iterations);
  timing_count_max(CNT_GMRES_MAX, gr.iterations);
  timing_count(CNT_NEWTON, 1);
  rc->newton_its_inc++;
  return NEWTON_NEXT;
}

/* u1 += du, its kinematics, |du| for the next correction test. */
static void newton_update(run_ctx *rc, newton_state *ns)
{
  const lidx n = rc->n;
  timing_start(PH_NEWMARK);
  for (lidx i = 0; i < n; i++) rc->u1[i] += rc->du[i];
  kinematics(rc);
  timing_stop(PH_NEWMARK);
  timing_start(PH_CONVERGENCE);
  ns->dun = norm2(rc, rc->du);
  timing_stop(PH_CONVERGENCE);
}

int newton(run_ctx *rc, real t1, real ramp)
{
  newton_state ns;
  newton_begin(rc, &ns, t1, ramp);
  for (int k = 0;; k++) {
    real rn = 0;
    int r = newton_evaluate(rc, &ns, k, &rn);
    if (r != NEWTON_NEXT) return r;
    if (newton_converged(rc, &ns, k, rn)) return absurd(rc) ? INC_ABSURD : INC_OK;
    if (newton_backtrack(rc, &ns, k, rn)) { k--; continue; }
    if (k >= rc->so.max_iter) return INC_NEWTON;
    const int kept = newton_use_kept(rc, &ns, k, rn);
    ns.prev_rel = rn / ns.ref;
    if (ns.lazy == 1 && !kept) { k--; continue; }   /* same iterate again, now with the matrices */
    ns.lazy = 0;
    r = newton_correction(rc, &ns, k, rn, kept, t1);
    if (r == NEWTON_AGAIN) { k--; continue; }
    if (r != NEWTON_NEXT) return r;
    newton_update(rc, &ns);
  }
}

/* gmres.c: restarted, right-preconditioned GMRES(m), classical Gram-Schmidt with
 * selective reorthogonalization.
 *
 * Mathematics. Solve A x = b with a right preconditioner M: GMRES works on A M^-1 u = b,
 * x = M^-1 u, so the residual it minimizes is the true one, r = b - A x (no preconditioned
 * norm to confuse the tolerance). One cycle from x0, r0 = b - A x0, beta = ||r0||:
 *
 *   v_1 = r0 / beta
 *   for j = 1..m (Arnoldi with classical Gram-Schmidt):
 *     w = A M^-1 v_j
 *     h_ij = <w, v_i> for all i <= j at once,  w <- w - sum_i h_ij v_i         (CGS)
 *     if ||w|| < 0.01 ||A M^-1 v_j|| (two digits cancelled): once more, c_i = <w, v_i>,
 *        w <- w - sum_i c_i v_i, h_ij += c_i              (selective reorthogonalization)
 *     h_{j+1,j} = ||w||,  v_{j+1} = w / h_{j+1,j}
 *   so that A M^-1 V_j = V_{j+1} Hbar_j with Hbar_j the (j+1) x j upper Hessenberg matrix.
 *   The iterate x_j = x0 + M^-1 V_j y_j minimizes ||b - A x|| = ||beta e_1 - Hbar_j y||.
 *   Givens rotations G_j = [c s; -s c] with c = h_jj / rho, s = h_{j+1,j} / rho,
 *   rho = hypot(h_jj, h_{j+1,j}), reduce Hbar_j to upper triangular R_j one column at a
 *   time and act on g = beta e_1; after column j, |g_{j+1}| is the residual norm of x_j
 *   (exact in exact arithmetic), so the cycle can stop without forming x_j.
 *   At the end of the cycle: y = R^-1 g (back substitution), x = x0 + M^-1 (V y): one
 *   preconditioner application per cycle, since M^-1 is linear (no flexible variant).
 *
 * Stopping. tol = max(rtol ||b||, atol). The Givens estimate |g_{j+1}| <= tol ends a cycle
 * early; convergence is declared on the TRUE residual ||b - A x||, recomputed at every
 * restart and at the end (the estimate drifts from it by round-off in long cycles). If the
 * true residual is still above tol, the next cycle starts from there. With
 * opt->trust_estimate the estimate that ended a cycle is taken as it is (one product less
 * per solve: Newton checks its own residual anyway).
 *
 * Breakdown. h_{j+1,j} = 0 (below 1e-14 ||A M^-1 v_j||) means K_j is invariant under A M^-1:
 * if R_jj != 0 the least-squares solution is exact ("happy breakdown", treated as converged
 * once the true residual confirms it); if R_jj = 0 as well, Hbar_j is singular, b has a part
 * outside the reachable space and no cycle can do better: GMRES_DIVERGED_BREAKDOWN, with x
 * the best iterate from the first j-1 columns.
 *
 * Reasons, not errors (PETSc): CONVERGED, DIVERGED_ITS (max_it Arnoldi steps spent),
 * DIVERGED_BREAKDOWN, DIVERGED_NANORINF (a NaN or Inf in a norm or in H; x is then the last
 * finite iterate). b = 0 gives x = 0, converged at 0 iterations. gmres_solve returns non-zero
 * only for bad arguments.
 *
 * Why CGS. Modified Gram-Schmidt needs its j dots one after the other: j + 1 reductions
 * per step and 2 j passes over w. CGS batches the j dots with ||w|| (the breakdown scale)
 * in one reduction and subtracts all projections in one pass (vec_maxpy), so a step costs
 * 2 reductions, 4 when it reorthogonalizes. CGS loses orthogonality through cancellation,
 * when w lies nearly in the span of V; a second pass then restores it ("twice is
 * enough", Giraud et al. 2005). The threshold is the lesson of a measurement: the
 * Daniel-Gragg-Kaufman-Stewart 1/sqrt(2) fired on nearly every step of the airbag's Jacobi
 * solves (doubling the orthogonalization) without saving one iteration against no second
 * pass at all; 0.01 never fired there and guards the cases where it matters. The cost per
 * step against MGS: docs/SOLVER.md.
 *
 * Parallel. Vectors have n local entries (system mode, or element mode whose ghost entries
 * the operators keep equal to their owners': the vector updates are element-wise, so the
 * copies stay equal, and the caller's dots sum the owned part only); every inner product goes through
 * op->dots, which the caller makes global with one Allreduce per call, and every branch
 * depends only on those global values, so all ranks take the same path and call apply and
 * precond (which exchange halos) the same number of times. Vector updates use vec.c
 * (OpenMP, fixed order: the same bits for any thread count).
 *
 * Work array (gmres_work_size): V (m+1 vectors), two temporaries, Hbar ((m+1) x m, column
 * major), cs, sn, g, y, and m + 1 projection coefficients.
 */
#include "gmres.h"

#include <math.h>
#include <stdlib.h>
#include "error.h"
#include "vec.h"

#define GMRES_BREAKDOWN_REL 1e-14
/* reorthogonalize when CGS cancelled more than two digits of ||w|| (squared ratio) */
#define GMRES_REORTH2 1e-4

size_t gmres_work_size(lidx n, int restart)
{
  size_t m = restart > 0 ? (size_t)restart : 1, nn = n > 0 ? (size_t)n : 0;
  return (m + 3) * nn + (m + 1) * m + 5 * m + 2;
}

const char *gmres_reason_name(int reason)
{
  switch (reason) {
  case GMRES_CONVERGED: return "converged";
  case GMRES_DIVERGED_ITS: return "not converged: iteration limit";
  case GMRES_DIVERGED_BREAKDOWN: return "not converged: breakdown (singular Hessenberg)";
  case GMRES_DIVERGED_NANORINF: return "not converged: NaN or Inf";
  default: return "unknown GMRES reason";
  }
}

int krylov_start(lidx n, real bnorm, real rnorm0, int finite, real *x, gmres_result *res)
{
  res->reason = GMRES_DIVERGED_ITS;
  res->iterations = 0;
  res->rnorm0 = res->rnorm = rnorm0;
  if (!finite || !isfinite(bnorm) || !isfinite(rnorm0)) {
    res->reason = GMRES_DIVERGED_NANORINF;
    return 1;
  }
  if (bnorm == 0) {            /* the solution of A x = 0 is x = 0, whatever the guess */
    vec_set(n, 0.0, x);
    res->reason = GMRES_CONVERGED;
    res->rnorm = 0;
    return 1;
  }
  return 0;
}

static void dots2(const gmres_op *op, const real *x0, const real *y0, const real *x1,
                  const real *y1, real out[2])
{
  const real *x[2] = { x0, x1 }, *y[2] = { y0, y1 };
  op->dots(op->ctx, 2, x, y, out);
}

/* w -= sum_{i < k} c[i] v_i, coefficients negated into neg (k <= m + 1 entries) */
static void subtract_projections(lidx n, int k, const real *c, const real *const *v, real *neg, real *w)
{
  for (int i = 0; i < k; i++) neg[i] = -c[i];
  vec_maxpy(n, k, neg, v, w);
}

static real dot1(const gmres_op *op, const real *x, const real *y)
{
  real out;
  op->dots(op->ctx, 1, &x, &y, &out);
  return out;
}

/* r = b - A x; returns nothing, the caller takes the norm (possibly batched) */
static void residual(const gmres_op *op, const real *b, const real *x, real *tmp, real *r)
{
  op->apply(op->ctx, x, tmp);
  vec_waxpy(op->n, -1.0, tmp, b, r);
}

int gmres_solve(const gmres_op *op, const real *b, real *x, const gmres_opts *opt,
                real *work, gmres_result *res)
{
  CHECK(op && op->apply && op->dots && b && x && opt && work && res, PS_EINTERNAL,
        "gmres_solve: NULL argument");
  CHECK(opt->restart >= 1, PS_EINPUT, "GMRES restart must be at least 1 (got %d)", opt->restart);
  CHECK(opt->max_it >= 0, PS_EINPUT, "GMRES iteration limit must be >= 0 (got %d)", opt->max_it);
  CHECK(op->n >= 0, PS_EINTERNAL, "gmres_solve: negative local length %d", (int)op->n);

  const lidx n = op->n;
  const int m = opt->restart;
  const size_t nn = (size_t)n, ld = (size_t)m + 1;
  real *V = work;                          /* v_i at V + i n, i = 0..m */
  real *t1 = V + ld * nn, *t2 = t1 + nn;
  real *H = t2 + nn;                       /* H[j ld + i] = h_ij (0-based) */
  real *cs = H + ld * (size_t)m, *sn = cs + m, *g = sn + m, *y = g + m + 1;
  real *z = y + m;                         /* m + 1 projection coefficients */
#define VEC(i) (V + (size_t)(i) * nn)

  real nr[2];
  if (opt->x0_zero) vec_copy(n, b, VEC(0));
  else residual(op, b, x, t1, VEC(0));
  dots2(op, b, b, VEC(0), VEC(0), nr);
  const real bnorm = sqrt(nr[0]);
  real beta = sqrt(nr[1]);
  if (krylov_start(n, bnorm, beta, 1, x, res)) return PS_OK;
  const real tol = fmax(opt->rtol * bnorm, opt->atol);
  /* vp[i] = v_i (i <= m), then m + 1 copies of the current w: the dots' argument lists */
  const real **vp = ps_malloc((2 * (size_t)m + 2) * sizeof *vp), **wp = vp + m + 1;
  for (int i = 0; i <= m; i++) vp[i] = VEC(i);

  int it = 0;
  for (;;) {
    if (beta <= tol) { res->reason = GMRES_CONVERGED; break; }
    if (it >= opt->max_it) { res->reason = GMRES_DIVERGED_ITS; break; }

    /* one cycle: Arnoldi (CGS, selective reorthogonalization) + Givens on g = beta e_1 */
    vec_scale(n, 1.0 / beta, VEC(0));
    g[0] = beta;
    int k = 0;                 /* columns of R to use */
    int broke = 0;             /* 1 happy breakdown, 2 singular */
    int bad = 0;               /* NaN or Inf */
    for (int j = 0; j < m && it < opt->max_it; j++) {
      real *w = VEC(j + 1), *h = H + (size_t)j * ld;
      if (op->precond) {
        op->precond(op->ctx, VEC(j), t1);
        op->apply(op->ctx, t1, w);
      } else {
        op->apply(op->ctx, VEC(j), w);
      }
      it++;

      /* CGS: h_ij = <w, v_i> for i <= j and ||w||^2 in one reduction (h[j + 1] takes the
       * norm for now), then w -= V h */
      for (int i = 0; i < j + 2; i++) wp[i] = w;
      op->dots(op->ctx, j + 2, vp, wp, h);           /* vp[j + 1] is w itself */
      const real wnorm0 = sqrt(h[j + 1]);
      subtract_projections(n, j + 1, h, vp, z, w);
      real hn2 = dot1(op, w, w);
      if (isfinite(hn2) && hn2 < GMRES_REORTH2 * h[j + 1]) {   /* cancellation: once more */
        op->dots(op->ctx, j + 1, vp, wp, y);
        subtract_projections(n, j + 1, y, vp, z, w);
        for (int i = 0; i <= j; i++) h[i] += y[i];
        hn2 = dot1(op, w, w);
      }
      real hn = sqrt(hn2);
      h[j + 1] = hn;

      int finite = isfinite(wnorm0) && isfinite(hn);
      for (int i = 0; i <= j; i++) finite = finite && isfinite(h[i]);
      if (!finite) { bad = 1; break; }

      /* apply the previous rotations to column j, then make the new one */
      for (int i = 0; i < j; i++) {
        real t = cs[i] * h[i] + sn[i] * h[i + 1];
        h[i + 1] = -sn[i] * h[i] + cs[i] * h[i + 1];
        h[i] = t;
      }
      real rho = hypot(h[j], h[j + 1]);
      if (rho == 0) { cs[j] = 1; sn[j] = 0; }
      else { cs[j] = h[j] / rho; sn[j] = h[j + 1] / rho; }
      h[j] = rho;
      h[j + 1] = 0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];

      if (hn <= GMRES_BREAKDOWN_REL * wnorm0) {
        if (rho <= GMRES_BREAKDOWN_REL * wnorm0) { broke = 2; k = j; }
        else { broke = 1; k = j + 1; }
        break;
      }
      vec_scale(n, 1.0 / hn, w);
      k = j + 1;
      if (fabs(g[j + 1]) <= tol) break;
    }
    res->iterations = it;
    if (bad) { res->reason = GMRES_DIVERGED_NANORINF; break; }

    /* y = R^-1 g, x += M^-1 V y */
    for (int i = k - 1; i >= 0; i--) {
      real s = g[i];
      for (int l = i + 1; l < k; l++) s -= H[(size_t)l * ld + i] * y[l];
      y[i] = s / H[(size_t)i * ld + i];
    }
    if (k > 0) {
      vec_set(n, 0.0, t1);
      vec_maxpy(n, k, y, vp, t1);
      if (op->precond) {
        op->precond(op->ctx, t1, t2);
        vec_axpy(n, 1.0, t2, x);
      } else {
        vec_axpy(n, 1.0, t1, x);
      }
    }

    if (opt->trust_estimate && broke == 0 && k > 0 && fabs(g[k]) <= tol) {
      res->rnorm = fabs(g[k]);
      res->reason = GMRES_CONVERGED;
      break;
    }
    residual(op, b, x, t1, VEC(0));
    beta = sqrt(dot1(op, VEC(0), VEC(0)));
    res->rnorm = beta;
    if (!isfinite(beta)) { res->reason = GMRES_DIVERGED_NANORINF; break; }
    if (beta <= tol) { res->reason = GMRES_CONVERGED; break; }
    if (broke == 2) { res->reason = GMRES_DIVERGED_BREAKDOWN; break; }
  }
  res->iterations = it;
  free(vp);
#undef VEC
  return PS_OK;
}

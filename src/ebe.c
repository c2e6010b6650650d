/* ebe.c: element loops, element-by-element products and the node gather (see ebe.h).
 *
 * Threads split each block's elements statically; a block holds one element type and
 * section, so equal element counts are equal work, and the threads of a rank stay
 * balanced by cost even when the rank mixes membranes, cables and payloads. */
#include "ebe.h"
#include "error.h"
#include "timing.h"
#include "lbsr.h"
#include "recover.h"
#ifdef PARASOL_SMPI
#include "env.h"
#include <smpi/smpi.h>
#endif

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Below this many elements a block runs on the calling thread: a fork-join costs more
 * than the work (the results are the same bits either way). */
#define EBE_OMP_MIN 64

static double thread_cpu_now(void)
{
#ifdef PARASOL_SMPI
  /* one thread per rank, and SMPI's clock_gettime is a call into the simulator that ends
   * the burst in progress (smpi_helpers.h): no per-thread figure to take */
  return 0.0;
#else
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
#endif
}

int ebe_create(decomp *d, ebe_ctx **out)
{
  ebe_ctx *e = ps_calloc(1, sizeof *e);
  e->d = d;
  e->corner = ps_calloc((size_t)(3 * d->nslot + 1), sizeof(real));
  e->pe = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  e->ce = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  e->cv = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  e->fscale = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  e->geo = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  e->hg = ps_calloc((size_t)d->nblock + 1, sizeof(real *));
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    if (b->type == ELEM_MASS) continue;  /* payloads: nodal mass only, no element matrix */
    if (b->type == ELEM_M3D4 && b->ms.hourglass > 0) {
      /* c = h m_e, the element's mass rho t A times the rate; stored as sqrt(c) g */
      e->hg[bi] = ps_calloc((size_t)b->nelem * 4 + 1, sizeof(real));
      for (lidx i = 0; i < b->nelem && e->hg[bi]; i++) {
        const real *Xe = b->X + (size_t)i * b->ndof;
        real g[4], *s = e->hg[bi] + 4 * (size_t)i;
        const real c = b->ms.hourglass * b->ms.rho * b->ms.t * membrane_area_elem(b->type, Xe);
        if (membrane_hourglass_mode(Xe, g) == KERN_OK && c > 0)
          for (int q = 0; q < 4; q++) s[q] = sqrt(c) * g[q];
      }
    }
    /* the reference frame at each Gauss point, once (its square roots and divisions): an
     * M3D4 with wrinkling 417 -> 259 ns force only, 998 -> 841 ns with the tangent
     * (experiments/kernels bench), the airbag's membrane kernels 7.88 -> 6.68 s per rank;
     * with it the pressure skips its reference check (pressure_force_elem_valid: M3D4
     * force 159 -> 79 ns, with the load stiffness 362 -> 298 ns; 6.68 -> 6.19 s) */
    const int gs = membrane_geom_size(b->type);
    if (gs > 0) {
      e->geo[bi] = ps_malloc(((size_t)b->nelem * gs + 1) * sizeof(real));
      for (lidx i = 0; i < b->nelem && e->geo[bi]; i++)
        if (membrane_geom_elem(b->type, b->X + (size_t)i * b->ndof, e->geo[bi] + (size_t)i * gs) != KERN_OK) {
          free(e->geo[bi]);
          e->geo[bi] = NULL;
        }
    }
    e->fscale[bi] = ps_calloc((size_t)b->nelem + 1, sizeof(real));
    /* b->K on first use (stored_K): with ebe_set_scatter the element pass sums K_e into the
     * local blocks and stores none. Untouched calloc pages are not resident, so this saves
     * address space and commit charge, not RSS (the airbag's maxrss 25.6 -> 25.5 MB per
     * rank): 5.8 MB per rank there, 1.15 GB for a 10^6-element M3D4 canopy, which counts
     * where the kernel does not overcommit (vm.overcommit_memory = 2) */
    if (kernel_is_membrane(b->type) && b->ms.wrinkle) b->wstate = ps_calloc((size_t)b->nelem * b->ngp, 1);
    if (b->type == ELEM_T3D2) b->slack = ps_calloc((size_t)b->nelem, sizeof(int));
  }
  e->nthreads = omp_get_max_threads();
  e->thread_cpu = ps_calloc((size_t)e->nthreads, sizeof(double));
#ifdef PARASOL_SMPI
  e->warm = env_on(env()->smpi_warm);
#endif
  *out = e;
  return PS_OK;
}

/* a membrane or cable block whose section has BETA damping, or an M3D4 block with HOURGLASS */
static int block_damped(const elem_block *b)
{
  if (kernel_is_membrane(b->type)) return b->ms.beta > 0 || (b->type == ELEM_M3D4 && b->ms.hourglass > 0);
  return b->type == ELEM_T3D2 && b->cs.beta > 0;
}

int ebe_set_rate(ebe_ctx *e, int on)
{
  int any = 0;
  for (int bi = 0; bi < e->d->nblock; bi++) any |= block_damped(&e->d->blocks[bi]);
  e->rate = on && any;
  return any;
}

long ebe_state_diff(ebe_ctx *e, int slot, int update, long counts[3])
{
  const decomp *d = e->d;
  long ch = 0, cn[3] = {0, 0, 0};
  unsigned char ***sp = &e->snap[slot];
  if (!*sp) *sp = ps_calloc((size_t)d->nblock + 1, sizeof(unsigned char *));
  for (int bi = 0; bi < d->nblock && *sp; bi++) {
    const elem_block *b = &d->blocks[bi];
    size_t np = b->wstate ? (size_t)b->nelem * b->ngp : b->slack ? (size_t)b->nelem : 0;
    if (!np) continue;
    if (!(*sp)[bi]) (*sp)[bi] = ps_calloc(np, 1);
    unsigned char *snap = (*sp)[bi];
    if (!snap) continue;
    for (size_t i = 0; i < np; i++) {
      unsigned char st = b->wstate ? b->wstate[i] : (unsigned char)(b->slack[i] != 0);
      if (b->wstate) cn[st == WRINKLE_SLACK ? 1 : 0] += st != WRINKLE_TAUT;
      else cn[2] += st;
      ch += st != snap[i];
      if (update) snap[i] = st;
    }
  }
  if (counts) for (int k = 0; k < 3; k++) counts[k] = cn[k];
  return ch;
}

long ebe_state_changes(ebe_ctx *e, long counts[3]) { return ebe_state_diff(e, EBE_SNAP_TRACE, 1, counts); }

void ebe_set_capture(ebe_ctx *e, int what)
{
  if (what && !e->corner9) e->corner9 = ps_calloc((size_t)(9 * e->d->nslot + 1), sizeof(real));
  if (what != e->capture) {
    e->captured = 0;
    /* payload slots are never written by the element pass: they must read +0 in either layout */
    if (e->corner9) memset(e->corner9, 0, (size_t)(9 * e->d->nslot) * sizeof(real));
  }
  e->capture = what;
}

int ebe_set_scatter(ebe_ctx *e, lbsr *A)
{
  if (A && e->nthreads != 1) A = NULL;
  if (A != e->scatter) e->captured = 0;
  e->scatter = A;
  return A != NULL;
}

/* A K_e's node diagonal (3 per node) or 3x3 node-diagonal blocks (9 per node, row-major):
 * from a stored K_e (panel layout, rowmajor = 0; w unused) or from the kernel's row-major
 * Kt times w (rowmajor = 1, the scatter path: the values store_panels would have stored) */
static inline real k_entry(const real *K, int rowmajor, real w, int nd, int r, int c)
{
  return rowmajor ? K[r * nd + c] * w : K[eblock_kidx(nd, r, c)];
}

static void diag_of(const real *K, int rowmajor, real w, int nnode, int what, real *o)
{
  const int nd = 3 * nnode;
  for (int a = 0; a < nnode; a++)
    for (int r = 0; r < 3; r++) {
      if (what == EBE_CAPTURE_BLOCKS)
        for (int c = 0; c < 3; c++) o[9 * a + 3 * r + c] = k_entry(K, rowmajor, w, nd, 3 * a + r, 3 * a + c);
      else o[3 * a + r] = k_entry(K, rowmajor, w, nd, 3 * a + r, 3 * a + r);
    }
}

static void free_loads(ebe_ctx *e)
{
  for (int k = 0; k < e->nload; k++) free(e->loads[k].elems);
  PS_FREE(e->loads);
  e->nload = 0;
  for (int bi = 0; bi < e->d->nblock; bi++) { PS_FREE(e->pe[bi]); PS_FREE(e->ce[bi]); PS_FREE(e->cv[bi]); }
}

void ebe_destroy(ebe_ctx **ep)
{
  ebe_ctx *e = *ep;
  if (!e) return;
  free_loads(e);
  for (int bi = 0; bi < e->d->nblock; bi++) {
    free(e->fscale[bi]); free(e->geo[bi]); free(e->hg[bi]);
    for (int k = 0; k < EBE_NSNAP; k++) if (e->snap[k]) free(e->snap[k][bi]);
    if (e->dmass) free(e->dmass[bi]);
  }
  for (int k = 0; k < EBE_NSNAP; k++) free(e->snap[k]);
  free(e->fscale); free(e->geo); free(e->hg); free(e->dmass); free(e->load_corner);
  free(e->pe); free(e->ce); free(e->cv); free(e->corner); free(e->corner9); free(e->thread_cpu);
  free(e->cell_out);
  free(e);
  *ep = NULL;
}

void ebe_set_step_loads(ebe_ctx *e, const model *m, int s)
{
  decomp *d = e->d;
  free_loads(e);
  const step *st = &m->steps[s];
  unsigned char *mark = ps_calloc((size_t)m->nelem + 1, 1);
  e->loads = ps_calloc((size_t)(st->ndload * d->nblock) + 1, sizeof *e->loads);
  for (int k = 0; k < st->ndload; k++) {
    const dload *dl = &st->dloads[k];
    if (dl->kind == DLOAD_GRAV) continue;  /* gravity is a nodal load (residual.c) */
    const set *es = &m->elsets[dl->elset];
    for (gidx i = 0; i < es->n; i++) mark[es->idx[i]] = 1;
    for (int bi = 0; bi < d->nblock; bi++) {
      elem_block *b = &d->blocks[bi];
      int ok = dl->kind == DLOAD_P ? kernel_is_membrane(b->type) : b->type == ELEM_T3D2;
      if (!ok) continue;
      lidx n = 0;
      for (lidx i = 0; i < b->nelem; i++) n += mark[b->gelem[i]];
      if (n == 0) continue;
      ebe_load *L = &e->loads[e->nload++];
      *L = (ebe_load){dl->kind, dl->amp, dl->value, {dl->dir[0], dl->dir[1], dl->dir[2]}, bi, n, NULL};
      L->elems = ps_malloc((size_t)n * sizeof *L->elems);
      n = 0;
      for (lidx i = 0; i < b->nelem; i++)
        if (mark[b->gelem[i]]) L->elems[n++] = i;
      if (dl->kind == DLOAD_P && !e->pe[bi]) e->pe[bi] = ps_calloc((size_t)b->nelem, sizeof(real));
      if (dl->kind == DLOAD_DRAG && !e->ce[bi]) {
        e->ce[bi] = ps_calloc((size_t)b->nelem, sizeof(real));
        e->cv[bi] = ps_calloc((size_t)(3 * b->nelem), sizeof(real));
      }
    }
    for (gidx i = 0; i < es->n; i++) mark[es->idx[i]] = 0;
  }
  free(mark);
}

void ebe_set_time(ebe_ctx *e, const model *m, real t, real ramp)
{
  decomp *d = e->d;
  for (int bi = 0; bi < d->nblock; bi++) {
    if (e->pe[bi]) memset(e->pe[bi], 0, (size_t)d->blocks[bi].nelem * sizeof(real));
    if (e->ce[bi]) {
      memset(e->ce[bi], 0, (size_t)d->blocks[bi].nelem * sizeof(real));
      memset(e->cv[bi], 0, (size_t)(3 * d->blocks[bi].nelem) * sizeof(real));
    }
  }
  for (int k = 0; k < e->nload; k++) {
    const ebe_load *L = &e->loads[k];
    real val = L->value * (L->amp >= 0 ? model_amplitude(m, L->amp, t) : ramp);
    for (lidx i = 0; i < L->n; i++) {
      lidx el = L->elems[i];
      if (L->kind == DLOAD_P) e->pe[L->block][el] += val;
      else {
        e->ce[L->block][el] += val;
        for (int c = 0; c < 3; c++) e->cv[L->block][3 * el + c] += val * L->vair[c];
      }
    }
  }
}

/* Gather corner slots into nodes: out[3n+c] = sum over the node's slots, ascending. */
static void gather_for_nodes(const decomp *d, const real *corner, real *out)
{
#pragma omp parallel for schedule(static) if (d->nloc >= 4 * EBE_OMP_MIN)
  for (lidx n = 0; n < d->nloc; n++) {
    real s0 = 0, s1 = 0, s2 = 0;
    for (lidx k = d->slot_ptr[n]; k < d->slot_ptr[n + 1]; k++) {
      const real *c = corner + 3 * (size_t)d->slot[k];
      s0 += c[0]; s1 += c[1]; s2 += c[2];
    }
    out[3 * n] = s0; out[3 * n + 1] = s1; out[3 * n + 2] = s2;
  }
}

static void elem_local(const elem_block *b, lidx i, const real *g, real *l)
{
  const lidx *cn = b->conn + (size_t)i * b->nnode;
  for (int a = 0; a < b->nnode; a++) {
    l[3 * a] = g[3 * cn[a]]; l[3 * a + 1] = g[3 * cn[a] + 1]; l[3 * a + 2] = g[3 * cn[a] + 2];
  }
}

/* One membrane element: internal force and tangent, minus pressure and its stiffness. */
static real sumsq(const real *x, int n)
{
  real s = 0;
  for (int k = 0; k < n; k++) s += x[k] * x[k];
  return s;
}

/* geo: element i's reference geometry (ebe_ctx.geo), NULL to compute it from X */
/* rt: the element's velocities for the damping stress (NULL: none) */
/* hg: the element's sqrt(c) g of hourglass damping (NULL: none), with rt's velocities */
static int membrane_elem(const elem_block *b, const real *geo, const real *hg, lidx i, const real *ue,
                         const kern_rate *rt, real p, real wK, real *Fe, real *Ke, real *scale)
{
  const real *Xe = b->X + (size_t)i * b->ndof;
  unsigned char *ws = b->wstate ? b->wstate + (size_t)i * b->ngp : NULL;
  /* a degenerate reference (geo NULL) fails with KERN_INVERTED either way */
  int st = geo ? membrane_force_elem_rate(b->type, geo, ue, rt, &b->ms, b->sigma0[i], Fe, Ke, ws)
               : membrane_force_elem(b->type, Xe, ue, &b->ms, b->sigma0[i], Fe, Ke, ws);
  int nd = b->ndof;
  if (hg && rt) membrane_hourglass_force(hg, rt->v, rt->cv, Fe, Ke);
  *scale = sumsq(Fe, nd);
  if (p != 0.0) {
    real fp[KERN_MAX_DOF], Kl[KERN_MAX_DOF * KERN_MAX_DOF];
    int sp = geo ? pressure_force_elem_valid(b->type, Xe, ue, p, fp, Ke ? Kl : NULL)
                 : pressure_force_elem(b->type, Xe, ue, p, fp, Ke ? Kl : NULL);
    if (sp > st) st = sp;
    *scale += sumsq(fp, nd);
    for (int k = 0; k < nd; k++) Fe[k] -= fp[k];
    if (Ke) for (int k = 0; k < nd * nd; k++) Ke[k] += Kl[k];
  }
  for (int k = 0; k < nd; k++) Fe[k] *= wK;   /* Ke is scaled by wK as it is stored (store_panels) */
  return st;
}

static int cable_elem(const elem_block *b, lidx i, const real *ue, const real *ve, const kern_rate *rt,
                      real c, const real *cvair, real wK, real cvel, real *Fe, real *Ke, real *scale)
{
  const real *Xe = b->X + (size_t)i * 6;
  int st = cable_force_elem_rate(Xe, ue, rt, &b->cs, Fe, Ke, &b->slack[i]);
  *scale = sumsq(Fe, 6);
  if (c != 0.0) {
    real fd[6], Cd[36], vair[3] = {cvair[0] / c, cvair[1] / c, cvair[2] / c};
    int sd = drag_force_elem(Xe, ve, c, vair, fd, Ke ? Cd : NULL);
    if (sd > st) st = sd;
    *scale += sumsq(fd, 6);
    for (int k = 0; k < 6; k++) Fe[k] -= fd[k];
    if (Ke) for (int k = 0; k < 36; k++) Ke[k] += cvel * Cd[k];
  }
  for (int k = 0; k < 6; k++) Fe[k] *= wK;   /* Ke is scaled by wK as it is stored (store_panels) */
  return st;
}

/* The corner slots of a block with element matrices; payload blocks have none, so their
 * corners are zeroed (they add nothing to a product) and NULL comes back. */
/* The stored element matrices of block b (not a payload's), allocated on first use: zero
 * until an element pass without ebe_set_scatter writes them. */
static real *stored_K(elem_block *b)
{
  if (!b->K) b->K = ps_calloc((size_t)b->nelem * b->ndof * b->ndof + 1, sizeof(real));
  return b->K;
}

static real *matrix_corners(ebe_ctx *e, const elem_block *b)
{
  real *corner = e->corner + 3 * (size_t)b->slot0;
  if (b->type != ELEM_MASS) return corner;
  memset(corner, 0, (size_t)(3 * b->nelem) * sizeof(real));
  return NULL;
}

/* The per-type dispatch: nnode a compile-time constant in each case (M3D3 3, M3D4 4,
 * M3D6 6, M3D8 8, M3D9 9, T3D2 2). */
#define EBE_TYPED(NN, CALL) switch (NN) { \
  case 2: { const int nn_ = 2; CALL; } break; case 3: { const int nn_ = 3; CALL; } break; \
  case 4: { const int nn_ = 4; CALL; } break; case 6: { const int nn_ = 6; CALL; } break; \
  case 8: { const int nn_ = 8; CALL; } break; case 9: { const int nn_ = 9; CALL; } break; \
  default: { const int nn_ = (NN); CALL; } break; }

/* Ks = wK Kt: Kt row-major (as the kernels write it) into the panel layout of eblock_kidx,
 * scaled on the way (the one pass that used to scale Kt in place), nnode a compile-time
 * constant through EBE_TYPED. With a run-time index per entry and a separate scaling pass
 * the layout cost ~0.2 us per M3D4, as much as the panels saved in the product. */
static inline __attribute__((always_inline)) void store_panels(const int nnode, const real *Kt, real wK,
                                                              real *Ks)
{
  const int nd = 3 * nnode, full = nd & ~3;
  for (int r = 0; r < full; r += 4)
    for (int c = 0; c < nd; c++)
      for (int q = 0; q < 4; q++) Ks[(size_t)r * nd + 4 * c + q] = Kt[(r + q) * nd + c] * wK;
  for (int r = full; r < nd; r++)
    for (int c = 0; c < nd; c++) Ks[(size_t)r * nd + c] = Kt[r * nd + c] * wK;
}

int ebe_force_for_elems(ebe_ctx *e, const real *u, const real *v, real wK, real cvel,
                        int want_K, real *F)
{
  decomp *d = e->d;
  int worst = KERN_OK;
#ifdef PARASOL_SMPI
  /* PARASOL_SMPI_WARM=1: the pass once outside SMPI's timed burst (smpi_bench_end/begin, the
   * timing module muted, whose MPI_Wtime would start a burst), so that the timed pass finds
   * the rank's code and data in cache, as on a cluster node of its own. In one SimGrid
   * process the other ranks' bursts evict both between two passes of a rank, and dlopen
   * privatization gives every rank its own copy of the code (docs/EXPERIMENTS.md §10d).
   * The pass is a function of u, v and the stored loads alone (states, forces, matrices and
   * the scattered blocks are overwritten), so the results are the same bits. */
  if (e->warm && !e->warming) {
    e->warming = 1;
    smpi_bench_end();
    timing_mute(1);
    (void)ebe_force_for_elems(e, u, v, wK, cvel, want_K, F);
    timing_mute(0);
    smpi_bench_begin();
    e->warming = 0;
  }
#endif
  lbsr *sc = want_K ? e->scatter : NULL;
  for (int t = 0; t < e->nthreads; t++) e->thread_cpu[t] = 0;
  if (sc) lbsr_zero(sc);   /* summed in the kernels' phases below */
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    real *corner = matrix_corners(e, b);   /* payloads: nodal mass only, no element force */
    if (!corner) continue;
    phase_id ph = b->type == ELEM_T3D2 ? PH_MAT_CABLE : PH_MAT_MEMBRANE;
    timing_start(ph);
    const real *pe = e->pe[bi], *ce = e->ce[bi], *cv = e->cv[bi];
    real *fs = e->fscale[bi];
    const int nd = b->ndof, cap = want_K ? e->capture : 0;
    const real *geo = e->geo[bi], *hg = e->hg[bi];
    const size_t gs = (size_t)membrane_geom_size(b->type);
    real *cap9 = cap ? e->corner9 + (size_t)(cap == EBE_CAPTURE_BLOCKS ? 9 : 3) * b->slot0 : NULL;
    if (want_K && !sc) stored_K(b);
    /* K_e = wK (Kt + dM (ca + cd d) / wK): the consistent mass beyond the lumped diagonal */
    const int damped = e->rate && v && block_damped(b);
    const real dmw = want_K && e->consistent && e->dmass && e->dmass[bi] && wK != 0.0
                         ? (e->mass_ca + e->mass_cd * b->damping) / wK : 0.0;
#pragma omp parallel reduction(max : worst) if (b->nelem >= EBE_OMP_MIN)
    {
      double c0 = thread_cpu_now();
      real ue[KERN_MAX_DOF], ve[KERN_MAX_DOF], Fe[KERN_MAX_DOF];
      real Kt[KERN_MAX_DOF * KERN_MAX_DOF];   /* row-major, as the kernels write it */
#pragma omp for schedule(static)
      for (lidx i = 0; i < b->nelem; i++) {
        real *Ke = want_K ? Kt : NULL;
        elem_local(b, i, u, ue);
        int st;
        const kern_rate rate = {ve, cvel}, *rt = damped ? &rate : NULL;
        if (b->type == ELEM_T3D2) {
          real c = ce ? ce[i] : 0.0;
          if (c != 0.0 || rt) elem_local(b, i, v, ve);
          st = cable_elem(b, i, ue, ve, rt, c, cv ? cv + 3 * i : NULL, wK, cvel, Fe, Ke, &fs[i]);
        } else {
          if (rt) elem_local(b, i, v, ve);
          st = membrane_elem(b, geo ? geo + (size_t)i * gs : NULL, hg ? hg + 4 * (size_t)i : NULL, i, ue, rt,
                             pe ? pe[i] : 0.0, wK, Fe, Ke, &fs[i]);
        }
        if (st > worst) worst = st;
        memcpy(corner + (size_t)i * nd, Fe, (size_t)nd * sizeof(real));
        if (Ke && dmw != 0.0) {   /* consistent mass beyond the lumped diagonal */
          const int nn = b->nnode;
          const real *m = e->dmass[bi] + (size_t)i * nn * nn;
          for (int a = 0; a < nn; a++)
            for (int q = 0; q < nn; q++) {
              const real v = dmw * m[a * nn + q];
              for (int r = 0; r < 3; r++) Kt[(3 * a + r) * nd + 3 * q + r] += v;
            }
        }
        if (Ke && sc) {   /* one thread (ebe_set_scatter): element order = each row's slot order */
          lbsr_add_elem(sc, b, i, Kt, wK);
          if (cap) diag_of(Kt, 1, wK, b->nnode, cap, cap9 + (size_t)i * (cap == EBE_CAPTURE_BLOCKS ? 3 : 1) * nd);
        } else if (Ke) {
          real *Ks = b->K + (size_t)i * nd * nd;
          EBE_TYPED(b->nnode, store_panels(nn_, Kt, wK, Ks))
          if (cap) diag_of(Ks, 0, 1.0, b->nnode, cap, cap9 + (size_t)i * (cap == EBE_CAPTURE_BLOCKS ? 3 : 1) * nd);
        }
      }
      e->thread_cpu[omp_get_thread_num()] += thread_cpu_now() - c0;
    }
    timing_stop(ph);
  }
  if (want_K) e->captured = e->capture;
  timing_start(PH_MAT_GATHER);
  gather_for_nodes(d, e->corner, F);
  timing_stop(PH_MAT_GATHER);
  timing_thread_cpu(e->nthreads, e->thread_cpu);
  return worst;
}

int ebe_load_for_elems(ebe_ctx *e, const real *u, const real *v, real *P)
{
  decomp *d = e->d;
  int worst = KERN_OK;
  if (!e->load_corner) e->load_corner = ps_calloc(3 * (size_t)d->nslot + 1, sizeof(real));
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    real *corner = e->load_corner + 3 * (size_t)b->slot0;
    const int nd = b->ndof;
    memset(corner, 0, (size_t)b->nelem * nd * sizeof(real));
    const real *pe = e->pe[bi], *ce = e->ce[bi], *cv = e->cv[bi];
    if (b->type == ELEM_MASS || (b->type == ELEM_T3D2 ? !ce : !pe)) continue;
#pragma omp parallel for schedule(static) reduction(max : worst) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++) {
      real ue[KERN_MAX_DOF], ve[KERN_MAX_DOF];
      const real *Xe = b->X + (size_t)i * nd;
      real *f = corner + (size_t)i * nd;
      int st = KERN_OK;
      elem_local(b, i, u, ue);
      if (b->type == ELEM_T3D2) {
        if (ce[i] == 0.0) continue;
        real vair[3] = {cv[3 * i] / ce[i], cv[3 * i + 1] / ce[i], cv[3 * i + 2] / ce[i]};
        elem_local(b, i, v, ve);
        st = drag_force_elem(Xe, ve, ce[i], vair, f, NULL);
      } else if (pe[i] != 0.0) {
        st = pressure_force_elem(b->type, Xe, ue, pe[i], f, NULL);
      }
      if (st > worst) worst = st;
    }
  }
  gather_for_nodes(d, e->load_corner, P);
  return worst;
}

real ebe_force_scale2(const ebe_ctx *e)
{
  real s = 0;
  for (int bi = 0; bi < e->d->nblock; bi++)
    if (e->fscale[bi])
      for (lidx i = 0; i < e->d->blocks[bi].nelem; i++) s += e->fscale[bi][i];
  return s;
}

/* ye = Ke xe, Ke in the panel layout of eblock_kidx (nd = 3 nnode). Each panel's four rows
 * are four independent sums fed by one contiguous load per column (vectorizable: 2 lanes
 * with SSE2, 4 with AVX2); each row is still summed left to right over c, so the bits are
 * those of the plain row loop whatever the vector width. always_inline, called with nnode
 * a constant per element type, so the loops unroll fully. Measured on the 5000 M3D4 of the
 * 50x50 airbag: docs/SOLVER.md. */
static inline __attribute__((always_inline)) void elem_matvec(const int nnode, const real *Ke,
                                                             const real *xe, real *ye)
{
  const int nd = 3 * nnode, full = nd & ~3;
  for (int r = 0; r < full; r += 4) {
    const real *pk = Ke + (size_t)r * nd;
    real s[4] = {0, 0, 0, 0};
    for (int c = 0; c < nd; c++) {
      const real xc = xe[c];
#pragma omp simd
      for (int q = 0; q < 4; q++) s[q] += pk[4 * c + q] * xc;
    }
    ye[r] = s[0]; ye[r + 1] = s[1]; ye[r + 2] = s[2]; ye[r + 3] = s[3];
  }
  for (int r = full; r < nd; r++) {
    const real *row = Ke + (size_t)r * nd;
    real s = 0;
    for (int c = 0; c < nd; c++) s += row[c] * xe[c];
    ye[r] = s;
  }
}

/* Element i's product out = K_i x_i; returns its connectivity. */
static inline __attribute__((always_inline)) const lidx *elem_product(const elem_block *b, const int nnode,
                                                                     lidx i, const real *x, real *out)
{
  real xe[KERN_MAX_DOF];
  const lidx *cn = b->conn + (size_t)i * nnode;
  for (int a = 0; a < nnode; a++) {
    xe[3 * a] = x[3 * cn[a]]; xe[3 * a + 1] = x[3 * cn[a] + 1]; xe[3 * a + 2] = x[3 * cn[a] + 2];
  }
  elem_matvec(nnode, b->K + (size_t)i * 9 * nnode * nnode, xe, out);
  return cn;
}

/* One thread: each element's product added straight into y, elements in slot order. A
 * node's terms then arrive in ascending slot order, starting from +0 (y is zeroed first),
 * exactly as the gather adds them, so the bits are those of the threaded path (payload
 * corners add nothing there either: they are +0). It saves the corner stores and the
 * gather's second pass. No OpenMP construct here: the outlined body of one would take
 * nnode as a run-time value again. */
static inline __attribute__((always_inline)) void block_scatter(const elem_block *b, const int nnode,
                                                               const real *x, real *y)
{
  for (lidx i = 0; i < b->nelem; i++) {
    real ye[KERN_MAX_DOF];
    const lidx *cn = elem_product(b, nnode, i, x, ye);
    for (int a = 0; a < nnode; a++) {
      real *yn = y + 3 * (size_t)cn[a];
      yn[0] += ye[3 * a]; yn[1] += ye[3 * a + 1]; yn[2] += ye[3 * a + 2];
    }
  }
}

/* an AVX2 clone beside the baseline one (PS_CLONES, kernel.h): the same bits */
PS_CLONES void ebe_apply(ebe_ctx *e, const real *x, real *y)
{
  decomp *d = e->d;
  const int serial = omp_get_max_threads() == 1;
  if (serial) memset(y, 0, (size_t)(3 * d->nloc) * sizeof(real));
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    const int nnode = b->nnode;
    if (b->type != ELEM_MASS) stored_K(b);
    if (serial) {
      if (b->type != ELEM_MASS) EBE_TYPED(nnode, block_scatter(b, nn_, x, y))
      continue;
    }
    real *corner = matrix_corners(e, b);
    if (!corner) continue;
#pragma omp parallel for schedule(static) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++)
      EBE_TYPED(nnode, elem_product(b, nn_, i, x, corner + (size_t)i * 3 * nn_))
  }
  if (!serial) gather_for_nodes(d, e->corner, y);
}

void ebe_diag(ebe_ctx *e, real *diag)
{
  decomp *d = e->d;
  if (e->capture == EBE_CAPTURE_DIAG && e->captured == EBE_CAPTURE_DIAG) {
    gather_for_nodes(d, e->corner9, diag);   /* stored by the element pass */
    return;
  }
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    real *corner = matrix_corners(e, b);
    const int nd = b->ndof;
    if (!corner) continue;
    stored_K(b);
#pragma omp parallel for schedule(static) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++)
      diag_of(b->K + (size_t)i * nd * nd, 0, 1.0, b->nnode, EBE_CAPTURE_DIAG, corner + (size_t)i * nd);
  }
  gather_for_nodes(d, e->corner, diag);
}

void ebe_diag_blocks(ebe_ctx *e, real *blk)
{
  decomp *d = e->d;
  if (!e->corner9) e->corner9 = ps_calloc((size_t)(9 * d->nslot + 1), sizeof(real));
  const int stored = e->capture == EBE_CAPTURE_BLOCKS && e->captured == EBE_CAPTURE_BLOCKS;
  if (!stored && e->capture) e->captured = 0;   /* corner9 is overwritten below */
  for (int bi = 0; bi < d->nblock && !stored; bi++) {
    elem_block *b = &d->blocks[bi];
    real *c9 = e->corner9 + 9 * (size_t)b->slot0;
    const int nd = b->ndof;
    if (b->type == ELEM_MASS) { memset(c9, 0, (size_t)(9 * b->nelem) * sizeof(real)); continue; }
    stored_K(b);
#pragma omp parallel for schedule(static) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++)
      diag_of(b->K + (size_t)i * nd * nd, 0, 1.0, b->nnode, EBE_CAPTURE_BLOCKS, c9 + 9 * (size_t)i * b->nnode);
  }
#pragma omp parallel for schedule(static) if (d->nloc >= 4 * EBE_OMP_MIN)
  for (lidx n = 0; n < d->nloc; n++) {
    real s[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (lidx k = d->slot_ptr[n]; k < d->slot_ptr[n + 1]; k++) {
      const real *c = e->corner9 + 9 * (size_t)d->slot[k];
      for (int q = 0; q < 9; q++) s[q] += c[q];
    }
    memcpy(blk + 9 * (size_t)n, s, sizeof s);
  }
}

/* Corner pass: per element, fill corner slots with (value per node) from a callback-free
 * switch; kind 0: lumped mass (m, d*m, 0); kind 1: gravity (m*g*dir) on masked elements. */
static void mass_corners(ebe_ctx *e, const unsigned char *mask, real g, const real dir[3])
{
  decomp *d = e->d;
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    real *corner = e->corner + 3 * (size_t)b->slot0;
    real secval = kernel_is_membrane(b->type) ? b->ms.t : b->type == ELEM_T3D2 ? b->cs.A : b->point_mass;
#pragma omp parallel for schedule(static) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++) {
      real mn[KERN_MAX_NODES];
      real *c = corner + (size_t)i * 3 * b->nnode;
      if (mask && !mask[b->gelem[i]]) { memset(c, 0, (size_t)(3 * b->nnode) * sizeof(real)); continue; }
      mass_lumped_elem(b->type, b->X + (size_t)i * b->ndof, b->rho, secval, mn);
      for (int a = 0; a < b->nnode; a++) {
        if (mask) {
          c[3 * a] = mn[a] * g * dir[0]; c[3 * a + 1] = mn[a] * g * dir[1]; c[3 * a + 2] = mn[a] * g * dir[2];
        } else {
          c[3 * a] = mn[a]; c[3 * a + 1] = b->damping * mn[a]; c[3 * a + 2] = 0.0;
        }
      }
    }
  }
}

void ebe_lumped_mass(ebe_ctx *e, real *m, real *dm)
{
  decomp *d = e->d;
  real *tmp = ps_malloc((size_t)(3 * d->nloc + 1) * sizeof(real));
  mass_corners(e, NULL, 0.0, NULL);
  gather_for_nodes(d, e->corner, tmp);
  for (lidx n = 0; n < d->nloc; n++) { m[n] = tmp[3 * n]; dm[n] = tmp[3 * n + 1]; }
  free(tmp);
}

void ebe_gravity(ebe_ctx *e, const set *s, gidx nelem_global, real g, const real dir[3], real *f)
{
  decomp *d = e->d;
  unsigned char *mask = ps_calloc((size_t)nelem_global + 1, 1);
  for (gidx i = 0; i < s->n; i++) mask[s->idx[i]] = 1;
  real un[3];
  kernel_unit_vector(dir, un);
  real *tmp = ps_malloc((size_t)(3 * d->nloc + 1) * sizeof(real));
  mass_corners(e, mask, g, un);
  gather_for_nodes(d, e->corner, tmp);
  for (lidx k = 0; k < 3 * d->nloc; k++) f[k] += tmp[k];
  free(tmp); free(mask);
}

/* Per cell, in the decomp's block order (the order the driver lists the cells in): the
 * Cauchy stress and Green-Lagrange strain tensors, the wrinkle-state fractions and the mean
 * principal 2nd P-K stresses (kernels/recover.h), into buffers this context owns. */
void ebe_cells_for_elems(ebe_ctx *e, const real *u, vtk_piece *p)
{
  decomp *d = e->d;
  if (!e->cell_out) e->cell_out = ps_malloc(((size_t)d->nelem * EBE_CELL_REALS + 1) * sizeof(real));
  real *sig = e->cell_out, *eps = sig + 6 * (size_t)d->nelem, *frac = eps + 6 * (size_t)d->nelem;
  real *pk2 = frac + 3 * (size_t)d->nelem;
  lidx k = 0;
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    for (lidx i = 0; i < b->nelem; i++, k++) {
      real ue[KERN_MAX_DOF];
      const real *Xe = b->X + (size_t)i * b->ndof;
      elem_local(b, i, u, ue);
      if (kernel_rule_of(b->type, 0))
        recover_membrane_elem(b->type, Xe, ue, &b->ms, b->sigma0[i], sig + 6 * k, eps + 6 * k,
                              pk2 + 2 * k, frac + 3 * k);
      else if (b->type == ELEM_T3D2) {
        recover_cable_elem(Xe, ue, &b->cs, sig + 6 * k, eps + 6 * k, frac + 3 * k);
        pk2[2 * k] = pk2[2 * k + 1] = 0;
      } else {
        for (int c = 0; c < 6; c++) sig[6 * k + c] = eps[6 * k + c] = 0;
        for (int c = 0; c < 3; c++) frac[3 * k + c] = 0;
        pk2[2 * k] = pk2[2 * k + 1] = 0;
      }
    }
  }
  p->stress = sig;
  p->strain = eps;
  p->wrinkle_frac = frac;
  p->pstress = pk2;
}

/* ---------- consistent mass (ebe.h) ---------- */

int ebe_set_mass(ebe_ctx *e, int consistent, real ca, real cd)
{
  decomp *d = e->d;
  int worst = KERN_OK;
  if (consistent && !e->dmass) {
    e->dmass = ps_calloc((size_t)d->nblock + 1, sizeof *e->dmass);
    for (int bi = 0; bi < d->nblock; bi++) {
      elem_block *b = &d->blocks[bi];
      if (b->type == ELEM_MASS) continue;   /* a point: its mass is the lumped one */
      const int nn = b->nnode;
      const real secval = b->type == ELEM_T3D2 ? b->cs.A : b->ms.t;
      real *dm = e->dmass[bi] = ps_malloc(((size_t)b->nelem * nn * nn + 1) * sizeof(real));
      for (lidx i = 0; i < b->nelem; i++) {
        real *m = dm + (size_t)i * nn * nn;
        int st = mass_consistent_elem(b->type, b->X + (size_t)i * b->ndof, b->rho, secval, m);
        if (st > worst) worst = st;
        for (int a = 0; a < nn; a++) {
          real row = 0;
          for (int c = 0; c < nn; c++) row += m[a * nn + c];
          m[a * nn + a] -= row;
        }
      }
    }
  }
  e->consistent = consistent;
  e->mass_ca = ca;
  e->mass_cd = cd;
  return worst;
}

void ebe_mass_apply(ebe_ctx *e, const real *z, real *y)
{
  decomp *d = e->d;
  for (int bi = 0; bi < d->nblock; bi++) {
    elem_block *b = &d->blocks[bi];
    real *corner = matrix_corners(e, b);
    if (!corner) continue;
    const int nn = b->nnode;
    const real *dm = e->dmass[bi], dd = b->damping;
#pragma omp parallel for schedule(static) if (b->nelem >= EBE_OMP_MIN)
    for (lidx i = 0; i < b->nelem; i++) {
      const lidx *cn = b->conn + (size_t)i * nn;
      const real *m = dm + (size_t)i * nn * nn;
      real *c = corner + (size_t)i * 3 * nn;
      for (int a = 0; a < nn; a++) {
        real s0 = 0, s1 = 0, s2 = 0;
        for (int q = 0; q < nn; q++) {
          const real *zq = z + 6 * (size_t)cn[q], mq = m[a * nn + q];
          s0 += mq * (zq[0] + dd * zq[3]);
          s1 += mq * (zq[1] + dd * zq[4]);
          s2 += mq * (zq[2] + dd * zq[5]);
        }
        c[3 * a] = s0; c[3 * a + 1] = s1; c[3 * a + 2] = s2;
      }
    }
  }
  gather_for_nodes(d, e->corner, y);
}

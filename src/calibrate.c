/* calibrate.c: `parasol calibrate` — time what the element phase of a run costs per element
 * of each type on this machine and turn the figures into cost weights. Kept apart from
 * weights.c so that reading a weights file never links element code.
 *
 * Two measurements per cost class (each membrane taut and wrinkled, T3D2, MASS):
 *   - the weight: one Newton iteration's element work on a single-type model of
 *     CALIB_NELEM elements, built in memory and set up as a run sets up one rank
 *     (decomp_create, ebe_create, lbsr_create on MPI_COMM_SELF): localize of u, the element
 *     pass with matrices (elem_local, kernel, element loads, corner store, node gather),
 *     globalize of F, and the assembly of the local block matrix that the default
 *     (assembled) product multiplies (lbsr.h); thread CPU time of the
 *     whole, divided by the element count. An element thus carries its share of its nodes'
 *     gather and assembly rows (a structured single-type mesh: ~4 nodes per Q9, 3 per Q8,
 *     1 per Q4, 2 per T6, 1/2 per T3, 1 per cable of a chain, 1 per point mass), which is what the parachute
 *     models at hand have too.
 *   - the kernel alone on one element (the former calibration), kept as comments in the
 *     weights file. */
#include "calibrate.h"
#include "lbsr.h"
#include "comm.h"
#include "ebe.h"
#include "error.h"
#include "timing.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Elements per calibration model: a rank's share of the models at hand (G12 at P = 2..16:
 * 136..1088 Q9 and 190..1536 cables per rank), not one element hot in cache. */
#define CALIB_NELEM 2048
/* Loads of the pass (the G12 scene's: canopy pressure, line drag). */
#define CALIB_PRESSURE 23.94
#define CALIB_DRAG 0.05

/* Thread CPU time: a neighbour stealing the core does not count against the kernel. */
static double calib_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Reference geometry (10 cm elements, Abaqus node order: corners, mid-sides, centre) and a
 * deformed state: taut = biaxial stretch 1 %/0.8 %; wrinkled = 2 % stretch in x, 1 %
 * shortening in y, so the tension-field branch runs; both with an out-of-plane bump. */
static int calib_membrane_state(int type, int wrinkled, real *X, real *u)
{
  static const real q9[9][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, 0}};
  static const real t6[6][2] = {{0, 0}, {2, 0}, {0, 2}, {1, 0}, {1, 1}, {0, 1}};
  const int nn = kernel_nnode(type), tri = type == ELEM_M3D3 || type == ELEM_M3D6;
  for (int a = 0; a < nn; a++) {
    const real *p = tri ? t6[a] : q9[a];
    X[3 * a] = 0.05 * p[0]; X[3 * a + 1] = 0.05 * p[1]; X[3 * a + 2] = 0;
    real fx = wrinkled ? 0.02 : 0.01, fy = wrinkled ? -0.01 : 0.008;
    u[3 * a] = fx * X[3 * a] + 0.002 * X[3 * a + 1];
    u[3 * a + 1] = fy * X[3 * a + 1];
    u[3 * a + 2] = 0.01 * X[3 * a] * X[3 * a + 1] + 1e-4 * a;
  }
  return nn;
}

static volatile double calib_sink;

/* ns per call of one kernel: batches of n calls, the fastest of 5 batch rates after a
 * warm-up (the least disturbed figure; cache and frequency noise only ever slow a batch). kind: 0 membrane, 1 cable, 2 mass. */
static double calib_time(int kind, int type, int wrinkle, double budget)
{
  real X[27], u[27], r[27], K[729], mm[9];
  membrane_sec ms = {2.068e8, 0.3, 3.048e-4, 94.25 / 9.81, wrinkle, 0, 0};
  cable_sec cs = {2.068e8, 4.65e-5, 94.25 / 9.81, 1, 0};
  unsigned char ws[9];
  int slack;
  const real g[3] = {0, 0, -9.81};
  real geo[KERN_MAX_GP * (2 * KERN_MAX_NODES + 7)];   /* as the solver: reference geometry once */
  if (kind == 0) { calib_membrane_state(type, wrinkle, X, u); membrane_geom_elem(type, X, geo); }
  else {
    memset(X, 0, sizeof X); memset(u, 0, sizeof u);
    X[3] = 0.25; u[3] = 0.0025; u[4] = 0.001; u[5] = -0.002;
  }
  long n = 1;
  double rates[5];
  for (int b = -1; b < 5; b++) {
    double t0 = calib_now(), t1;
    for (;;) {
      for (long i = 0; i < n; i++) {
        u[0] += 1e-12;    /* a changing input keeps the call inside the loop */
        if (kind == 0) membrane_force_elem_geo(type, geo, u, &ms, 0, r, K, ws);
        else if (kind == 1) cable_force_elem(X, u, &cs, r, K, &slack);
        else { mass_lumped_elem(ELEM_MASS, X, 0, 998.0, mm); gravity_force_elem(1, mm, g, r); }
        calib_sink += r[0];
      }
      t1 = calib_now();
      if (t1 - t0 >= budget / 6 || b < 0) break;
      n *= 2;   /* batch too short to time: double it and retime */
      t0 = calib_now();
    }
    if (b >= 0) rates[b] = (t1 - t0) * 1e9 / (double)n;
  }
  double best = rates[0];
  for (int i = 1; i < 5; i++) if (rates[i] < best) best = rates[i];
  return best;
}

/* ---- the element phase as a run executes it ---- */

/* Node (i, j) of the lattice at half the element size, nx elements wide: all of it (Q9, T6),
 * or without the element centres (odd i and j: Q8, whose rows alternate 2 nx + 1 and nx + 1
 * nodes). */
static gidx calib_node(int type, gidx nx, gidx i, gidx j)
{
  if (type != ELEM_M3D8) return j * (2 * nx + 1) + i;
  return (j / 2) * (3 * nx + 2) + (j % 2 ? 2 * nx + 1 + i / 2 : i);
}

/* Single-type model of about n elements, everything a run's decomp needs: nodes, elements,
 * one section, one material (the G12 scene's fabric/cord values, damping 2). kind as in
 * calib_time. Membranes: a structured grid of 10 cm elements, 32 wide (M3D3, M3D6: two per
 * square); cables: one straight chain of 25 cm segments; point masses: one per node. */
static void calib_model(model *m, int kind, int type, int wrinkle, gidx n)
{
  model_init(m);
  snprintf(m->path, sizeof m->path, "calibrate");
  int nen = kind == 0 ? kernel_nnode(type) : kind == 1 ? 2 : 1;
  const int tri = type == ELEM_M3D3 || type == ELEM_M3D6;
  const int st = type == ELEM_M3D3 || type == ELEM_M3D4 ? 1 : 2; /* quadratic: half-size lattice */
  gidx nx = 32, ny = 1, nel = n, nnode = 0;
  if (kind == 0) {
    gidx squares = tri ? (n + 1) / 2 : n;
    ny = (squares + nx - 1) / nx;
    nel = tri ? 2 * nx * ny : nx * ny;
    nnode = (st * nx + 1) * (st * ny + 1);
    if (type == ELEM_M3D8) nnode -= nx * ny;
  } else nnode = kind == 1 ? n + 1 : n;
  m->nnode = nnode;
  m->X = ps_calloc((size_t)(3 * nnode), sizeof *m->X);
  m->node_id = ps_malloc((size_t)nnode * sizeof *m->node_id);
  for (gidx a = 0; a < nnode; a++) m->node_id[a] = a + 1;
  m->nelem = nel;
  m->etype = ps_malloc((size_t)nel * sizeof *m->etype);
  m->esec = ps_calloc((size_t)nel, sizeof *m->esec);
  m->elem_id = ps_malloc((size_t)nel * sizeof *m->elem_id);
  m->eptr = ps_malloc((size_t)(nel + 1) * sizeof *m->eptr);
  m->eind = ps_malloc((size_t)(nel * nen) * sizeof *m->eind);
  for (gidx e = 0; e < nel; e++) {
    m->etype[e] = type; m->elem_id[e] = e + 1; m->eptr[e] = e * nen;
  }
  m->eptr[nel] = nel * nen;
  const real h = kind == 0 ? 0.1 : 0.25;
  if (kind == 0) {
    gidx w = st * nx + 1;
    for (gidx j = 0; j <= st * ny; j++)
      for (gidx i = 0; i < w; i++) {
        if (type == ELEM_M3D8 && i % 2 && j % 2) continue;
        real *X = m->X + 3 * (st == 1 ? j * w + i : calib_node(type, nx, i, j));
        X[0] = h * (real)i / st; X[1] = h * (real)j / st; X[2] = 0;
      }
#define CALIB_N(i, j) (st == 1 ? (j) * w + (i) : calib_node(type, nx, i, j))
    gidx *c = m->eind;
    for (gidx q = 0; q < nx * ny; q++) {
      gidx i = st * (q % nx), j = st * (q / nx);
      if (type == ELEM_M3D3) {   /* two triangles, counter-clockwise */
        *c++ = CALIB_N(i, j); *c++ = CALIB_N(i + 1, j); *c++ = CALIB_N(i, j + 1);
        *c++ = CALIB_N(i + 1, j); *c++ = CALIB_N(i + 1, j + 1); *c++ = CALIB_N(i, j + 1);
      } else if (type == ELEM_M3D6) {   /* corners, then mid-sides 1-2, 2-3, 3-1 */
        *c++ = CALIB_N(i, j); *c++ = CALIB_N(i + 2, j); *c++ = CALIB_N(i, j + 2);
        *c++ = CALIB_N(i + 1, j); *c++ = CALIB_N(i + 1, j + 1); *c++ = CALIB_N(i, j + 1);
        *c++ = CALIB_N(i + 2, j); *c++ = CALIB_N(i + 2, j + 2); *c++ = CALIB_N(i, j + 2);
        *c++ = CALIB_N(i + 2, j + 1); *c++ = CALIB_N(i + 1, j + 2); *c++ = CALIB_N(i + 1, j + 1);
      } else {
        *c++ = CALIB_N(i, j); *c++ = CALIB_N(i + st, j); *c++ = CALIB_N(i + st, j + st); *c++ = CALIB_N(i, j + st);
        if (st == 2) {
          *c++ = CALIB_N(i + 1, j); *c++ = CALIB_N(i + 2, j + 1); *c++ = CALIB_N(i + 1, j + 2);
          *c++ = CALIB_N(i, j + 1);
        }
        if (type == ELEM_M3D9) *c++ = CALIB_N(i + 1, j + 1);
      }
    }
#undef CALIB_N
  } else {
    for (gidx a = 0; a < nnode; a++) m->X[3 * a] = h * (real)a;
    for (gidx e = 0; e < nel; e++) {
      m->eind[nen * e] = e;
      if (kind == 1) m->eind[nen * e + 1] = e + 1;
    }
  }
  m->nmat = 1;
  m->mats = ps_calloc(1, sizeof *m->mats);
  snprintf(m->mats[0].name, sizeof m->mats[0].name, "CALIBRATE");
  m->mats[0].E = 2.068e8; m->mats[0].nu = 0.3; m->mats[0].rho = kind == 0 ? 94.25 / 9.81 : 1100;
  m->mats[0].damping = 2; m->mats[0].has_elastic = 1;
  m->mats[0].no_compression = kind == 0 ? wrinkle : 1;
  m->nsec = 1;
  m->secs = ps_calloc(1, sizeof *m->secs);
  m->secs[0] = (section){kind == 0 ? SEC_MEMBRANE : kind == 1 ? SEC_SOLID : SEC_MASS, 0,
                         kind == 2 ? -1 : 0, kind == 0 ? 3.048e-4 : kind == 1 ? 4.65e-5 : 998.0, 0};
  m->nelset = 1;
  m->elsets = ps_calloc(1, sizeof *m->elsets);
  snprintf(m->elsets[0].name, sizeof m->elsets[0].name, "ALL");
  m->elsets[0].n = nel;
  m->elsets[0].idx = ps_malloc((size_t)nel * sizeof *m->elsets[0].idx);
  for (gidx e = 0; e < nel; e++) m->elsets[0].idx[e] = e;
}

/* A deformed state at the nodes (element mode, 3 per local node): membranes as in
 * calib_membrane_state (taut: biaxial 1 %/0.8 %; wrinkled: +2 % x, -1 % y) with an
 * out-of-plane ripple; cables stretched 1 % with a transverse sag; masses displaced. */
static void calib_state(const decomp *d, int kind, int wrinkle, real *u, real *v)
{
  for (lidx l = 0; l < d->nloc; l++) {
    const real *X = d->X + 3 * l;
    real *ul = u + 3 * l;
    if (kind == 0) {
      real fx = wrinkle ? 0.02 : 0.01, fy = wrinkle ? -0.01 : 0.008;
      ul[0] = fx * X[0] + 0.002 * X[1];
      ul[1] = fy * X[1];
      ul[2] = 1e-3 * sin(31.0 * X[0]) * cos(17.0 * X[1]);
    } else {
      ul[0] = 0.01 * X[0]; ul[1] = 1e-3 * sin(5.0 * X[0]); ul[2] = -2e-3 * cos(3.0 * X[0]);
    }
    v[3 * l] = 0.1; v[3 * l + 1] = -0.05; v[3 * l + 2] = 0.2;
  }
}

typedef struct {
  double total;      /* ns per element: pass with matrices + globalize + block assembly */
  double assemble;   /* ... of which the block assembly */
  double force;      /* ns per element of a force-only pass (Newton's lazy evaluations) */
} calib_pass_t;

/* One cost class through the run's element phase; kind as in calib_time; drag: cables
 * with air drag (ELEM_T3D2 only). Fastest of 5 batches after a warm-up, thread CPU time. */
static int calib_pass(int kind, int type, int wrinkle, int drag, double budget, calib_pass_t *res)
{
  model m;
  calib_model(&m, kind, type, wrinkle, CALIB_NELEM);
  int *part = ps_calloc((size_t)m.nelem, sizeof *part);
  int *owner = ps_calloc((size_t)m.nnode, sizeof *owner);
  decomp *d = NULL;
  ebe_ctx *e = NULL;
  lbsr *a = NULL;
  int st = decomp_create(MPI_COMM_SELF, &m, part, owner, &d);
  free(part); free(owner);
  if (st) { model_destroy(&m); return st; }
  st = ebe_create(d, &e);
  if (!st) st = lbsr_create(d, &a);
  if (st) { ebe_destroy(&e); decomp_destroy(&d); model_destroy(&m); return st; }
  for (int bi = 0; bi < d->nblock; bi++) {   /* element loads as ebe_set_time leaves them */
    const elem_block *b = &d->blocks[bi];
    if (kernel_is_membrane(b->type)) {
      e->pe[bi] = ps_calloc((size_t)b->nelem, sizeof(real));
      for (lidx i = 0; i < b->nelem; i++) e->pe[bi][i] = CALIB_PRESSURE;
    } else if (b->type == ELEM_T3D2 && drag) {
      e->ce[bi] = ps_calloc((size_t)b->nelem, sizeof(real));
      e->cv[bi] = ps_calloc((size_t)(3 * b->nelem), sizeof(real));
      for (lidx i = 0; i < b->nelem; i++) { e->ce[bi][i] = CALIB_DRAG; e->cv[bi][3 * i + 2] = CALIB_DRAG * 8.5; }
    }
  }
  size_t nv = (size_t)(3 * d->nloc + 3);
  real *u = ps_calloc(nv, sizeof *u), *v = ps_calloc(nv, sizeof *v), *F = ps_calloc(nv, sizeof *F);
  calib_state(d, kind, wrinkle, u, v);
  const double ne = (double)d->nelem;
  double best = HUGE_VAL, best_asm = 0, best_force = HUGE_VAL;
  long n = 1;
  timing_reset();
  for (int b = -1; b < 5 && !st; b++) {
    double tp, ta, tf;
    for (;;) {
      tp = ta = tf = 0;
      for (long r = 0; r < n && !st; r++) {
        double t0 = calib_now();
        timing_start(PH_MATRICES);
        comm_localize(d->trace, u, 3);
        comm_localize(d->trace, v, 3);
        int ks = ebe_force_for_elems(e, u, v, 0.9, 50.0, 1, F);
        comm_globalize(d->trace, F, 3);
        double t1 = calib_now();
        lbsr_assemble(a, d);
        timing_stop(PH_MATRICES);
        double t2 = calib_now();
        /* the lazy evaluation of a converging Newton iteration: forces only */
        comm_localize(d->trace, u, 3);
        comm_localize(d->trace, v, 3);
        ks |= ebe_force_for_elems(e, u, v, 0.9, 50.0, 0, F);
        comm_globalize(d->trace, F, 3);
        double t3 = calib_now();
        tp += t1 - t0; ta += t2 - t1; tf += t3 - t2;
        if (ks != KERN_OK && !st) st = ps_error(PS_EINTERNAL, "calibrate: kernel status %d on the %s model", ks, kernel_name(type));
        calib_sink += F[0];
      }
      if (st || b < 0 || tp + ta + tf >= budget / 6) break;
      n *= 2;
    }
    if (b >= 0 && tp + ta < best * ne * 1e-9 * (double)n) {
      best = (tp + ta) * 1e9 / ((double)n * ne);
      best_asm = ta * 1e9 / ((double)n * ne);
    }
    if (b >= 0 && tf * 1e9 / ((double)n * ne) < best_force) best_force = tf * 1e9 / ((double)n * ne);
  }
  timing_reset();
  res->total = best; res->assemble = best_asm; res->force = best_force;
  free(u); free(v); free(F);
  lbsr_destroy(&a);
  ebe_destroy(&e);
  decomp_destroy(&d);
  model_destroy(&m);
  return st;
}

int calibrate_weights(balance_weights *w, double seconds)
{
  CHECK(seconds > 0, PS_EINPUT, "calibrate: time budget must be positive (got %g s)", seconds);
  int init = 0;
  MPI_Initialized(&init);
  CHECK(init, PS_EINTERNAL, "calibrate: MPI is not initialised (the element pass needs MPI_COMM_SELF)");
  balance_weights_default(w);
  /* one thread: a rank's element-phase CPU with --threads 1, as the balance study runs */
  int nthr = omp_get_max_threads();
  omp_set_num_threads(1);
  /* a quarter of the budget for the kernels alone, the rest for the element passes:
   * ELEM_NMEMB membranes x 2 + cable + mass each (+ the drag cable in the pass) */
  double per_k = seconds / 4 / (2 * ELEM_NMEMB + 2), per_p = seconds * 3 / 4 / (2 * ELEM_NMEMB + 3);
  int st = 0;
  calib_pass_t p;
  for (int t = 0; t < ELEM_NMEMB && !st; t++)
    for (int wr = 0; wr < 2 && !st; wr++) {
      int k = wr ? ELEM_NTYPES + t : t;
      w->kernel[k] = calib_time(0, t, wr, per_k);
      st = calib_pass(0, t, wr, 0, per_p, &p);
      if (wr) w->cost_wrinkle[t] = p.total; else w->cost[t] = p.total;
      w->assemble[k] = p.assemble; w->force_only[k] = p.force;
    }
  if (!st) {
    w->kernel[ELEM_T3D2] = calib_time(1, ELEM_T3D2, 0, per_k);
    st = calib_pass(1, ELEM_T3D2, 0, 0, per_p, &p);
    w->cost[ELEM_T3D2] = p.total; w->assemble[ELEM_T3D2] = p.assemble; w->force_only[ELEM_T3D2] = p.force;
  }
  if (!st) {
    st = calib_pass(1, ELEM_T3D2, 0, 1, per_p, &p);
    w->cable_drag = p.total;
  }
  if (!st) {
    w->kernel[ELEM_MASS] = calib_time(2, ELEM_MASS, 0, per_k);
    st = calib_pass(2, ELEM_MASS, 0, 0, per_p, &p);
    w->cost[ELEM_MASS] = p.total; w->assemble[ELEM_MASS] = p.assemble; w->force_only[ELEM_MASS] = p.force;
  }
  omp_set_num_threads(nthr);
  if (st) return st;
  char host[64] = "this machine";
  if (gethostname(host, sizeof host) != 0) snprintf(host, sizeof host, "this machine");
  host[sizeof host - 1] = '\0';
  time_t now = time(NULL);
  char date[32] = "";
  strftime(date, sizeof date, "%Y-%m-%d %H:%M", localtime(&now));
  snprintf(w->source, sizeof w->source, "calibrated on %.60s, %s", host, date);
  for (int k = 0; k < ELEM_NTYPES; k++)
    CHECK(w->cost[k] > 0 && isfinite(w->cost[k]), PS_EINTERNAL, "calibrate: non-positive time for type %d", k);
  return 0;
}

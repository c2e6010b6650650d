/* amg_util.h: a flat membrane patch (M3D4) with a few T3D2 cables hanging from one edge,
 * read from a generated deck, partitioned, decomposed and given element matrices at a
 * stretched state; plus the element-by-element K_eff product of operator.c's op_apply, Jacobi
 * and the dots callback, for the AMG tests (t360-t369) and experiments/solver/bench.c. */
#ifndef PARASOL_AMG_UTIL_H
#define PARASOL_AMG_UTIL_H

#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "balance.h"
#include "amg.h"
#include "comm.h"
#include "deck.h"
#include "decomp.h"
#include "ebe.h"
#include "error.h"
#include "gmres.h"
#include "model.h"
#include "vec.h"

#define FAIL(...) do { fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
                       fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); \
                       MPI_Abort(MPI_COMM_WORLD, 1); exit(1); } while (0)

typedef struct {
  int nx, ny;          /* elements per side */
  double side;         /* m */
  double E, nu, thick; /* membrane */
  int ncable;          /* cables hanging from the y = 0 edge (0: none) */
  double cableEA;      /* E * area of the cables */
  double stretch;      /* in-plane biaxial strain of the state u */
  double wave;         /* out-of-plane wave amplitude of u (m) */
} patch_spec;

typedef struct {
  MPI_Comm comm;
  int rank, nranks;
  model m;
  decomp *d;
  ebe_ctx *e;
  lidx n, nl;              /* system dofs, element-mode dofs */
  real *u, *v, *F;         /* element mode */
  real *xl, *yl;           /* element-mode work */
  real *Dg, *dinv;         /* system mode */
  unsigned char *fixed;    /* system mode */
} patch;

/* Deck of the patch: nodes (nx+1)(ny+1) on z = 0, then the cable ends at z = -side/4. */
static inline char *patch_deck(const patch_spec *s, size_t *len)
{
  size_t cap = 4096 + (size_t)(s->nx + 1) * (s->ny + 1) * 160 + (size_t)s->ncable * 160;
  char *b = malloc(cap);
  size_t k = 0;
  int w = s->nx + 1, nn = w * (s->ny + 1);
  k += snprintf(b + k, cap - k, "*HEADING\nAMG test patch\n*NODE\n");
  for (int j = 0; j <= s->ny; j++)
    for (int i = 0; i <= s->nx; i++)
      k += snprintf(b + k, cap - k, "%d, %.17g, %.17g, 0\n", 1 + j * w + i, s->side * i / s->nx,
                    s->side * j / s->ny);
  for (int c = 0; c < s->ncable; c++) {
    int i = (int)((long)(c + 1) * s->nx / (s->ncable + 1));
    k += snprintf(b + k, cap - k, "%d, %.17g, %.17g, %.17g\n", nn + 1 + c, s->side * i / s->nx,
                  -0.25 * s->side, -0.25 * s->side);
  }
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=M3D4, ELSET=SKIN\n");
  for (int j = 0; j < s->ny; j++)
    for (int i = 0; i < s->nx; i++) {
      int n0 = 1 + j * w + i;
      k += snprintf(b + k, cap - k, "%d, %d, %d, %d, %d\n", 1 + j * s->nx + i, n0, n0 + 1, n0 + 1 + w, n0 + w);
    }
  if (s->ncable) {
    k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=T3D2, ELSET=LINES\n");
    for (int c = 0; c < s->ncable; c++) {
      int i = (int)((long)(c + 1) * s->nx / (s->ncable + 1));
      k += snprintf(b + k, cap - k, "%d, %d, %d\n", s->nx * s->ny + 1 + c, 1 + i, nn + 1 + c);
    }
  }
  k += snprintf(b + k, cap - k, "*MATERIAL, NAME=FABRIC\n*ELASTIC\n%.17g, %.17g\n*DENSITY\n10\n",
                s->E, s->nu);
  k += snprintf(b + k, cap - k, "*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=FABRIC\n%.17g\n", s->thick);
  if (s->ncable)
    k += snprintf(b + k, cap - k, "*MATERIAL, NAME=LINE\n*ELASTIC\n%.17g, 0.3\n*DENSITY\n1000\n"
                  "*SOLID SECTION, ELSET=LINES, MATERIAL=LINE\n1\n", s->cableEA);
  k += snprintf(b + k, cap - k, "*STEP\n*DYNAMIC, ALPHA=-0.1\n1e-4, 1e-3\n*END STEP\n");
  *len = k;
  return b;
}

/* Global node index of patch node (i, j). */
static inline gidx patch_node(const patch_spec *s, int i, int j) { return (gidx)j * (s->nx + 1) + i; }

/* Read, partition (metis on more than one rank), decompose, element pass at the state u. */
static inline void patch_create(MPI_Comm comm, const patch_spec *s, patch *p)
{
  memset(p, 0, sizeof *p);
  p->comm = comm;
  MPI_Comm_rank(comm, &p->rank);
  MPI_Comm_size(comm, &p->nranks);
  size_t len;
  char *deck = patch_deck(s, &len);
  if (deck_read_buffer("patch.inp", deck, len, &p->m)) FAIL("deck: %s", ps_errmsg());
  free(deck);
  int *part = calloc((size_t)p->m.nelem, sizeof *part), *owner = calloc((size_t)p->m.nnode, sizeof *owner);
  if (p->nranks > 1) {
    balance_weights w;
    balance_weights_default(&w);
    if (balance_partition(&p->m, "metis", p->nranks, &w, part)) FAIL("partition: %s", ps_errmsg());
  }
  balance_node_owners(&p->m, part, p->nranks, owner);
  if (decomp_create(comm, &p->m, part, owner, &p->d)) FAIL("decomp: %s", ps_errmsg());
  free(part); free(owner);
  if (ebe_create(p->d, &p->e)) FAIL("ebe: %s", ps_errmsg());
  decomp *d = p->d;
  p->n = 3 * d->nown; p->nl = 3 * d->nloc;
  p->u = calloc((size_t)p->nl + 3, sizeof(real));
  p->v = calloc((size_t)p->nl + 3, sizeof(real));
  p->F = calloc((size_t)p->nl + 3, sizeof(real));
  p->xl = calloc((size_t)p->nl + 3, sizeof(real));
  p->yl = calloc((size_t)p->nl + 3, sizeof(real));
  p->Dg = calloc((size_t)p->n + 3, sizeof(real));
  p->dinv = calloc((size_t)p->n + 3, sizeof(real));
  p->fixed = calloc((size_t)p->n + 3, 1);
  const double L = s->side, xc = 0.5 * L;
  for (lidx l = 0; l < d->nloc; l++) {
    const real *X = d->X + 3 * l;
    if (X[2] < -1e-12 * L) {  /* cable end: pull down so the cable is taut */
      p->u[3 * l + 2] = -s->stretch * 0.25 * L;
      continue;
    }
    p->u[3 * l] = s->stretch * (X[0] - xc);
    p->u[3 * l + 1] = s->stretch * (X[1] - xc);
    p->u[3 * l + 2] = s->wave * sin(M_PI * X[0] / L) * sin(2 * M_PI * X[1] / L);
  }
  if (ebe_force_for_elems(p->e, p->u, p->v, 1.0, 0.0, 1, p->F) != KERN_OK) FAIL("element pass");
}

/* Fix component c of global node g (if this rank owns it). */
static inline void patch_fix(patch *p, gidx g, int c);

/* The tests' standard constraints and diagonal: corner pinned, an edge node's z and another's
 * y fixed (nodes with fixed and free components), the cable ends fixed; Dg = 4 + 0.5 c +
 * 0.01 (node mod 7), an inertia-like diagonal that varies from node to node. */
static inline void patch_standard_setup(patch *p, const patch_spec *s)
{
  for (int c = 0; c < 3; c++) patch_fix(p, patch_node(s, 0, 0), c);
  patch_fix(p, patch_node(s, s->nx, s->ny / 2), 2);
  patch_fix(p, patch_node(s, s->nx / 2, s->ny), 1);
  gidx nmem = (gidx)(s->nx + 1) * (s->ny + 1);
  for (int k = 0; k < s->ncable; k++)
    for (int c = 0; c < 3; c++) patch_fix(p, nmem + k, c);
  for (lidx l = 0; l < p->d->nown; l++)
    for (int c = 0; c < 3; c++) p->Dg[3 * l + c] = 4.0 + 0.5 * c + 0.01 * (real)(p->d->gnode[l] % 7);
}

static inline void patch_destroy(patch *p)
{
  ebe_destroy(&p->e);
  decomp_destroy(&p->d);
  model_destroy(&p->m);
  free(p->u); free(p->v); free(p->F); free(p->xl); free(p->yl); free(p->Dg); free(p->dinv);
  free(p->fixed);
}

/* Fix component c of global node g (if this rank owns it). */
static inline void patch_fix(patch *p, gidx g, int c)
{
  lidx l = decomp_local(p->d, g);
  if (l >= 0 && l < p->d->nown) p->fixed[3 * l + c] = 1;
}

/* operator.c's op_apply: y = fixed ? x : K (x with fixed zeroed) + Dg x. */
static inline void patch_apply(void *ctx, const real *x, real *y)
{
  patch *p = ctx;
  for (lidx i = 0; i < p->n; i++) p->xl[i] = p->fixed[i] ? 0.0 : x[i];
  comm_localize(p->d->trace, p->xl, 3);
  ebe_apply(p->e, p->xl, p->yl);
  comm_globalize(p->d->trace, p->yl, 3);
  for (lidx i = 0; i < p->n; i++) y[i] = p->fixed[i] ? x[i] : p->yl[i] + p->Dg[i] * x[i];
}

/* Jacobi diagonal as the solver builds it (newton.c's Dg, precond.c's point Jacobi). */
static inline void patch_jacobi_setup(patch *p)
{
  ebe_diag(p->e, p->yl);
  comm_globalize(p->d->trace, p->yl, 3);
  for (lidx i = 0; i < p->n; i++) {
    real dg = p->yl[i] + p->Dg[i];
    p->dinv[i] = p->fixed[i] || dg == 0.0 ? 1.0 : 1.0 / dg;
  }
}

static inline void patch_jacobi(void *ctx, const real *x, real *y)
{
  patch *p = ctx;
  for (lidx i = 0; i < p->n; i++) y[i] = p->dinv[i] * x[i];
}

static inline void patch_dots(void *ctx, int nd, const real *const *x, const real *const *y, real *out)
{
  patch *p = ctx;
  vec_dots_blocked(p->n, nd, x, y, out);
  MPI_Allreduce(MPI_IN_PLACE, out, nd, MPI_DOUBLE, MPI_SUM, p->comm);
}

/* GMRES on K_eff (element-by-element) with the given preconditioner and its context. */
typedef struct { patch *p; void (*pc)(void *, const real *, real *); void *pc_ctx; } patch_solver;

static inline void ps_apply(void *c, const real *x, real *y) { patch_apply(((patch_solver *)c)->p, x, y); }
static inline void ps_pc(void *c, const real *x, real *y)
{
  patch_solver *s = c;
  s->pc(s->pc_ctx, x, y);
}
static inline void ps_dots(void *c, int nd, const real *const *x, const real *const *y, real *out)
{
  patch_dots(((patch_solver *)c)->p, nd, x, y, out);
}

static inline gmres_result patch_solve(patch *p, void (*pc)(void *, const real *, real *), void *pc_ctx,
                                       const real *b, real *x, real rtol, int restart, int max_it)
{
  patch_solver s = {p, pc, pc_ctx};
  gmres_op op = {p->n, ps_apply, ps_pc, ps_dots, &s};
  gmres_opts o = {rtol, 0.0, restart, max_it, 1, 0};   /* x is zeroed below */
  gmres_result r;
  real *work = malloc(sizeof(real) * gmres_work_size(p->n, restart));
  for (lidx i = 0; i < p->n; i++) x[i] = 0.0;
  if (gmres_solve(&op, b, x, &o, work, &r)) FAIL("gmres: %s", ps_errmsg());
  free(work);
  return r;
}

static inline real patch_max_abs(MPI_Comm comm, const real *x, lidx n);

/* Solve K_eff x = b with two preconditioners (rtol, GMRES(30), max_it); both must converge
 * and agree to 1e-6 of max|x|. Their results in r1, r2. */
static inline void patch_same_solution(patch *p, void (*pc1)(void *, const real *, real *), void *c1,
                                       const char *n1, void (*pc2)(void *, const real *, real *), void *c2,
                                       const char *n2, const real *b, real rtol, int max_it,
                                       gmres_result *r1, gmres_result *r2)
{
  real *x1 = calloc((size_t)p->n + 1, sizeof(real)), *x2 = calloc((size_t)p->n + 1, sizeof(real));
  *r1 = patch_solve(p, pc1, c1, b, x1, rtol, 30, max_it);
  *r2 = patch_solve(p, pc2, c2, b, x2, rtol, 30, max_it);
  if (r1->reason != GMRES_CONVERGED || r2->reason != GMRES_CONVERGED)
    FAIL("GMRES did not converge (%s %d, %s %d)", n1, r1->reason, n2, r2->reason);
  for (lidx i = 0; i < p->n; i++) x1[i] -= x2[i];
  real dx = patch_max_abs(p->comm, x1, p->n), xs = patch_max_abs(p->comm, x2, p->n);
  if (!(dx <= 1e-6 * xs)) FAIL("%s and %s solutions differ by %.3e (|x| %.3e)", n1, n2, dx, xs);
  free(x1); free(x2);
}

static inline real patch_max_abs(MPI_Comm comm, const real *x, lidx n)
{
  real m = 0;
  for (lidx i = 0; i < n; i++) m = fmax(m, fabs(x[i]));
  MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm);
  return m;
}

#endif

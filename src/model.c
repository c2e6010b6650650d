/* model.c: life cycle and lookups of the global model. */
#include "model.h"
#include "error.h"
#include "kernel.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>
#include <strings.h>

void model_init(model *m)
{
  memset(m, 0, sizeof *m);
  m->solver = (solver_opts){-1, -1, -1, -1, -1, PRECOND_DEFAULT, FORCING_DEFAULT, PREDICT_DEFAULT, PRODUCT_DEFAULT,
                            GLOB_DEFAULT, TANGENT_DEFAULT, MASS_DEFAULT, KRYLOV_DEFAULT};
}

static void set_free(set *s, int n)
{
  for (int i = 0; i < n; i++) free(s[i].idx);
  free(s);
}

void model_destroy(model *m)
{
  free(m->node_id); free(m->X);
  free(m->elem_id); free(m->etype); free(m->eptr); free(m->eind); free(m->esec);
  free(m->sigma0);
  free(m->mats); free(m->secs);
  set_free(m->nsets, m->nnset);
  set_free(m->elsets, m->nelset);
  for (int i = 0; i < m->namp; i++) { free(m->amps[i].t); free(m->amps[i].a); }
  free(m->amps);
  free(m->bcs); free(m->init_vel); free(m->prints);
  for (int s = 0; s < m->nstep; s++) {
    step *st = &m->steps[s];
    free(st->bcs); free(st->cloads); free(st->dloads); free(st->prints);
  }
  free(m->steps);
  free(m->node_order); free(m->elem_order);
  model_init(m);
}

static int find_set(const set *s, int n, const char *name)
{
  for (int i = 0; i < n; i++)
    if (strcasecmp(s[i].name, name) == 0) return i;
  return -1;
}

int model_find_nset(const model *m, const char *name) { return find_set(m->nsets, m->nnset, name); }
int model_find_elset(const model *m, const char *name) { return find_set(m->elsets, m->nelset, name); }

int model_find_material(const model *m, const char *name)
{
  for (int i = 0; i < m->nmat; i++)
    if (strcasecmp(m->mats[i].name, name) == 0) return i;
  return -1;
}

int model_find_amplitude(const model *m, const char *name)
{
  for (int i = 0; i < m->namp; i++)
    if (strcasecmp(m->amps[i].name, name) == 0) return i;
  return -1;
}

/* qsort has no context argument: sort (id, index) pairs instead. */
typedef struct { gidx id, idx; } id_pair;

static int id_pair_cmp(const void *a, const void *b)
{
  gidx x = ((const id_pair *)a)->id, y = ((const id_pair *)b)->id;
  return (x > y) - (x < y);
}

static gidx *sorted_order(const gidx *ids, gidx n)
{
  id_pair *p = ps_malloc((size_t)n * sizeof *p);
  for (gidx i = 0; i < n; i++) p[i] = (id_pair){ids[i], i};
  qsort(p, (size_t)n, sizeof *p, id_pair_cmp);
  gidx *order = ps_malloc((size_t)n * sizeof *order);
  for (gidx i = 0; i < n; i++) order[i] = p[i].idx;
  free(p);
  return order;
}

void model_build_maps(model *m)
{
  free(m->node_order); free(m->elem_order);
  m->node_order = sorted_order(m->node_id, m->nnode);
  m->elem_order = sorted_order(m->elem_id, m->nelem);
}

static gidx lookup(const gidx *ids, const gidx *order, gidx n, gidx id)
{
  gidx lo = 0, hi = n - 1;
  while (lo <= hi) {
    gidx mid = lo + (hi - lo) / 2, v = ids[order[mid]];
    if (v == id) return order[mid];
    if (v < id) lo = mid + 1; else hi = mid - 1;
  }
  return -1;
}

gidx model_node_index(const model *m, gidx id) { return lookup(m->node_id, m->node_order, m->nnode, id); }
gidx model_elem_index(const model *m, gidx id) { return lookup(m->elem_id, m->elem_order, m->nelem, id); }

real model_amplitude(const model *m, int amp, real t)
{
  if (amp < 0) return 1.0;
  const amplitude *a = &m->amps[amp];
  if (a->n == 0) return 1.0;
  if (t <= a->t[0]) return a->a[0];
  for (int i = 1; i < a->n; i++)
    if (t <= a->t[i]) {
      real w = (t - a->t[i - 1]) / (a->t[i] - a->t[i - 1]);
      return a->a[i - 1] + w * (a->a[i] - a->a[i - 1]);
    }
  return a->a[a->n - 1];
}

/* Names of the *SOLVER choices, indexed by their enums (index 0: not given). */
static const char *const precond_names[] = {"default", "jacobi", "amg", "bjacobi", "twolevel"};
static const char *const forcing_names[] = {"default", "fixed", "ew"};
static const char *const predictor_names[] = {"default", "newmark", "taylor"};
static const char *const product_names[] = {"default", "ebe", "assembled"};
static const char *const glob_names[] = {"default", "lm", "backtrack"};
static const char *const tangent_names[] = {"default", "fresh", "kept", "auto"};
static const char *const mass_names[] = {"default", "lumped", "consistent"};
static const char *const krylov_names[] = {"default", "gmres", "cg"};
#define NNAMES(t) ((int)(sizeof t / sizeof t[0]))
_Static_assert(NNAMES(precond_names) == PRECOND_TWOLEVEL + 1, "a name for every PRECOND_*");
_Static_assert(NNAMES(forcing_names) == FORCING_EW + 1, "a name for every FORCING_*");
_Static_assert(NNAMES(predictor_names) == PREDICT_TAYLOR + 1, "a name for every PREDICT_*");
_Static_assert(NNAMES(product_names) == PRODUCT_ASSEMBLED + 1, "a name for every PRODUCT_*");
_Static_assert(NNAMES(glob_names) == GLOB_BACKTRACK + 1, "a name for every GLOB_*");
_Static_assert(NNAMES(tangent_names) == TANGENT_AUTO + 1, "a name for every TANGENT_*");
_Static_assert(NNAMES(mass_names) == MASS_CONSISTENT + 1, "a name for every MASS_*");
_Static_assert(NNAMES(krylov_names) == KRYLOV_CG + 1, "a name for every KRYLOV_*");
/* the run header's words for the values it shows in full */
static const char *const forcing_shown[] = {"default", "fixed GMRES TOL", "Eisenstat-Walker"};
static const char *const product_shown[] = {"default", "element by element", "assembled (local blocks)"};
static const char *const tangent_shown[] = {"default", "fresh every iteration", "kept near convergence", "kept while the states hold"};
static const char *const krylov_shown[] = {"default", "GMRES", "CG"};

#define CHOICE(param, option, names, deck_list, option_list, field, label, shown, json) \
  {param, option, names, NNAMES(names), deck_list, option_list, offsetof(solver_opts, field), label, shown, json}
const solver_choice solver_choices[SOLVER_NCHOICE] = {
  [SOLVER_PRECOND] = CHOICE("PRECONDITIONER", "--precond", precond_names, "JACOBI, BJACOBI, TWOLEVEL or AMG",
                            "jacobi, bjacobi, twolevel or amg", precond, "preconditioner", NULL, "precond"),
  [SOLVER_FORCING] = CHOICE("FORCING", "--forcing", forcing_names, "EW or FIXED", "fixed or ew", forcing,
                            "forcing", forcing_shown, "forcing"),
  [SOLVER_PREDICTOR] = CHOICE("PREDICTOR", NULL, predictor_names, "NEWMARK or TAYLOR", NULL, predictor, NULL, NULL, NULL),
  [SOLVER_PRODUCT] = CHOICE("PRODUCT", "--product", product_names, "EBE or ASSEMBLED", "ebe or assembled", product,
                            "product", product_shown, "product"),
  [SOLVER_GLOBALIZATION] = CHOICE("GLOBALIZATION", NULL, glob_names, "LM or BACKTRACK", NULL, globalization, NULL, NULL, NULL),
  [SOLVER_TANGENT] = CHOICE("TANGENT", "--tangent", tangent_names, "FRESH, KEPT or AUTO", "fresh, kept or auto", tangent,
                            "matrices", tangent_shown, "tangent"),
  /* mass: the header says it on a line of its own, and only when it is consistent */
  [SOLVER_MASS] = CHOICE("MASS", "--mass", mass_names, "LUMPED or CONSISTENT", "lumped or consistent", mass, NULL, NULL, "mass"),
  [SOLVER_KRYLOV] = CHOICE("KRYLOV", "--krylov", krylov_names, "CG or GMRES", "cg or gmres", krylov, "krylov",
                           krylov_shown, "krylov"),
};
#undef CHOICE

#define VALUE(param, field, integer, lo, hi, range, def) {param, offsetof(solver_opts, field), integer, lo, hi, range, def}
const solver_value solver_values[SOLVER_NVALUE] = {
  [SOLVER_NEWTON_TOL] = VALUE("NEWTON TOL", newton_tol, 0, 0, 0, "must be > 0", 1e-6),
  [SOLVER_GMRES_TOL] = VALUE("GMRES TOL", gmres_tol, 0, 0, 1, "must lie in (0, 1)", 1e-6),
  [SOLVER_MAX_ITER] = VALUE("MAX ITER", max_iter, 1, 1, INT_MAX, NULL, 20),
  [SOLVER_RESTART] = VALUE("RESTART", restart, 1, 1, SOLVER_RESTART_MAX, NULL, 30),
  [SOLVER_MAX_GMRES] = VALUE("MAX GMRES", max_gmres, 1, 1, INT_MAX, NULL, 2000),
};
#undef VALUE

const char *solver_choice_name(const solver_choice *c, int v) { return v > 0 && v < c->nnames ? c->names[v] : c->names[0]; }

int solver_choice_value(const solver_choice *c, const char *name)
{
  for (int v = 1; v < c->nnames; v++)
    if (!strcasecmp(name, c->names[v])) return v;
  return 0;
}

/* Not given: jacobi keeps the study's element-by-element product, the others take the
 * assembled one (the airbag's products 2.2x faster on 1 rank, 1.5x on 2; docs/SOLVER.md). */
int product_resolve(int product, int precond)
{
  if (product != PRODUCT_DEFAULT) return product;
  return precond == PRECOND_JACOBI ? PRODUCT_EBE : PRODUCT_ASSEMBLED;
}

/* Not given: CG with the symmetric preconditioners (jacobi, bjacobi), GMRES with the others
 * (amg's smoothers and twolevel's multiplicative cycle need not be symmetric). CG against
 * GMRES with bjacobi: the study's airbag 1.5x, G12's 10 steps 1.6x, the first second of the
 * G12 opening 1.6x faster on 2 ranks (docs/SOLVER.md). */
int krylov_resolve(int krylov, int precond)
{
  if (krylov != KRYLOV_DEFAULT) return krylov;
  return precond == PRECOND_JACOBI || precond == PRECOND_BJACOBI ? KRYLOV_CG : KRYLOV_GMRES;
}

solver_opts model_solver_opts(const model *m, int s)
{
  /* bjacobi: the fastest preconditioner measured on every scene (docs/EXPERIMENTS.md §7:
   * the study's airbag on 2 ranks 47.9 s, against 105.0 s with jacobi and 225.8 s with amg).
   * Eisenstat-Walker forcing: 2.6x faster on the airbag than GMRES TOL at every solve. It ends
   * each increment inside NEWTON TOL rather than orders of magnitude below it, as the fixed
   * tolerance does by accident: a deck that wants equilibrium to 1e-9 says NEWTON TOL=1e-9
   * (t410's catenary does); FORCING=FIXED, --forcing fixed is the study's way.
   * The Newmark predictor (a1 = 0 as the first iterate) needs fewer Newton iterations than the
   * constant-acceleration Taylor one on every deck measured (the airbag: 1594 against 1839,
   * 43.2 s against 48.0 s on 2 ranks with EW; docs/EXPERIMENTS.md §7).
   * LM step control: no cut-back left on the airbag (3 with the halvings alone), 28.9 s
   * against 31.8 s on 2 ranks, 45.6 s against 80.0 s for its first 150 steps on 1 rank
   * (docs/THEORY.md).
   * Matrices kept while the states hold (TANGENT=AUTO): the kept ones (TANGENT=KEPT) make
   * the airbag ~6 % faster (19.5 s against 20.7 s, medians of 5 alternating runs on 2 ranks,
   * docs/EXPERIMENTS.md §9), but a correction from an older tangent of other states (cables
   * that went slack) weakens what the correction test measures; AUTO keeps KEPT's cases only
   * where no Gauss point or cable changed state since those matrices were formed, with the
   * same speed on the airbag (549 kept solves against KEPT's 553). FRESH is one option away
   * (docs/THEORY.md). */
  const solver_opts def = {0, 0, 0, 0, 0, PRECOND_BJACOBI, FORCING_EW, PREDICT_NEWMARK,
                           PRODUCT_DEFAULT, GLOB_LM, TANGENT_AUTO, MASS_LUMPED, KRYLOV_DEFAULT};
  const solver_opts *ms = &m->solver, *ss = (s >= 0 && s < m->nstep) ? &m->steps[s].solver : ms;
  solver_opts o = def;
  /* the numeric values (solver_values): the step's, else the model's, else the default; a
   * value < 0 is "not given" */
  for (int k = 0; k < SOLVER_NVALUE; k++) {
    const solver_value *v = &solver_values[k];
    const void *st = solver_value_cfield(ss, v), *mo = solver_value_cfield(ms, v);
    void *out = solver_value_field(&o, v);
    if (v->integer) {
      const int a = *(const int *)st, b = *(const int *)mo;
      *(int *)out = a >= 0 ? a : (b >= 0 ? b : (int)v->def);
    } else {
      const real a = *(const real *)st, b = *(const real *)mo;
      *(real *)out = a >= 0 ? a : (b >= 0 ? b : v->def);
    }
  }
  /* the enum choices: 0 (PRECOND_DEFAULT, ...) is "not given"; the product stays so when
   * neither gives it (product_resolve decides, after --precond) */
#define PICK_ENUM(f) o.f = ss->f ? ss->f : (ms->f ? ms->f : def.f)
  PICK_ENUM(precond); PICK_ENUM(forcing); PICK_ENUM(predictor); PICK_ENUM(product); PICK_ENUM(globalization);
  PICK_ENUM(tangent); PICK_ENUM(mass); PICK_ENUM(krylov);
#undef PICK_ENUM
  /* bjacobi stays the default with automatic increments too, though amg wins where they grow
   * large: the coarse G12 canopy's 6 s took 17.9 s with amg and 107.8 s with bjacobi, but the
   * full G12's opening, at increments of ~6e-5 s, reached t = 0.090 s in 150 s with bjacobi
   * and t = 0.056 s with amg (experiments/opening). Choosing per increment is the next step. */
  /* An AMG-preconditioned solve that has not converged in 200 iterations is stagnating:
   * Newton does better with that iterate than with 1800 more (airbag, n = 20: same Newton
   * count, 45 % fewer GMRES iterations). Jacobi legitimately needs ~10^3. */
  if (ss->max_gmres < 0 && ms->max_gmres < 0 && o.precond == PRECOND_AMG) o.max_gmres = 200;
  return o;
}

void model_type_counts(const model *m, gidx *counts)
{
  for (int t = 0; t < ELEM_NTYPES; t++) counts[t] = 0;
  for (gidx e = 0; e < m->nelem; e++) counts[m->etype[e]]++;
}

void step_dt_bounds(const step *st, real *dt_min, real *dt_max)
{
  /* Abaqus's defaults: the smaller of the initial increment and 1e-5 of the step time; no
   * maximum short of the step time */
  *dt_min = st->dt_min > 0 ? st->dt_min : fmin(st->dt, 1e-5 * st->total);
  *dt_max = st->dt_max > 0 ? fmin(st->dt_max, st->total) : st->total;
}

/* model.h: the global model as the deck reader builds it on rank 0 (DESIGN §1, §8).
 *
 * Everything is 0-based indices into the model's own arrays; deck ids are kept beside
 * them for messages and output. Elements are a flat list in deck order (balance/ and
 * METIS want eptr/eind); per-rank element blocks are built from it by decomp.c.
 */
#ifndef PARASOL_MODEL_H
#define PARASOL_MODEL_H

#include "types.h"

#define MODEL_NAME_LEN 80

typedef struct {
  char name[MODEL_NAME_LEN]; /* as the deck spells it (case kept; compared case-insensitively) */
  real E, nu;                /* *ELASTIC */
  real rho;                  /* *DENSITY (mass per volume), 0 if absent */
  real damping;              /* *DAMPING, ALPHA=d: C = d M, 0 if absent */
  real damping_beta;         /* *DAMPING, BETA=b: damping stress b D_el dE/dt (Kelvin-Voigt), 0 if absent */
  real damping_hourglass;    /* *DAMPING, HOURGLASS=h: M3D4's hourglass velocity damped by h m_e [1/s], 0 if absent */
  int has_elastic;
  int no_compression;        /* *NO COMPRESSION */
} material;

enum { SEC_MEMBRANE = 0, SEC_SOLID, SEC_MASS };

typedef struct {
  int kind;       /* SEC_* */
  int elset;      /* index into model.elsets */
  int material;   /* index into model.mats, -1 for SEC_MASS */
  real value;     /* thickness, area or mass */
  int line;       /* deck line, for messages */
} section;

typedef struct {
  char name[MODEL_NAME_LEN];
  gidx n;
  gidx *idx;      /* node indices (NSET) or element indices (ELSET), in deck order, unique */
} set;

typedef struct { gidx node; int dof; real value; } bc;          /* dof 0..2 */
typedef struct { gidx node; int dof; real value; int amp; } cload; /* amp -1: constant */

enum { DLOAD_P = 0, DLOAD_GRAV, DLOAD_DRAG };
typedef struct {
  int kind;       /* DLOAD_* */
  int elset;      /* index into model.elsets (the reader makes one for a single element id) */
  real value;     /* p, g or c */
  real dir[3];    /* GRAV: direction (nx,ny,nz) as given; DRAG: air velocity (default 0) */
  int amp;        /* -1: constant */
} dload;

typedef struct {
  char name[MODEL_NAME_LEN];
  int n;
  real *t, *a;    /* piecewise linear, t increasing; constant beyond the ends */
} amplitude;

/* jacobi: the study's point Jacobi; bjacobi: nodal 3x3 block Jacobi (both element by
 * element, no assembled matrix); amg: BoomerAMG on the assembled K_eff; twolevel: block
 * Jacobi plus an aggregation coarse space built element by element (docs/SOLVER.md). */
enum { PRECOND_DEFAULT = 0, PRECOND_JACOBI, PRECOND_AMG, PRECOND_BJACOBI, PRECOND_TWOLEVEL };

/* GMRES tolerance per Newton iteration: the fixed GMRES TOL, or the Eisenstat-Walker
 * forcing term (never tighter than GMRES TOL). */
enum { FORCING_DEFAULT = 0, FORCING_FIXED, FORCING_EW };

/* First Newton iterate of a dynamic increment: newmark u1 = u0 + dt v0 + dt^2 (1/2 - beta) a0
 * (a1 = 0), or taylor u1 = u0 + dt v0 + dt^2/2 a0 (a1 = a0, constant acceleration, the
 * study's). */
enum { PREDICT_DEFAULT = 0, PREDICT_NEWMARK, PREDICT_TAYLOR };

/* Newton's step control after a rejected step (the residual more than doubled: the step is
 * halved until it is not, as always): lm also weights the inertia diagonal of the next
 * solves by 1 + mu (Levenberg-Marquardt in the mass metric: mu = max(1, 4 mu) per rejection,
 * mu / 4 per accepted step, kept across increments; dynamic steps only); backtrack: the
 * halvings only. */
enum { GLOB_DEFAULT = 0, GLOB_LM, GLOB_BACKTRACK };

/* GMRES's operator product: ebe, the study's element-by-element K_e x_e; assembled, the
 * rank's element matrices summed once per Newton iteration into a local block-sparse
 * matrix (lbsr.h; same product to round-off, ~2x faster). Not given: ebe with jacobi (the
 * study's method unchanged), assembled otherwise (product_resolve). */
enum { PRODUCT_DEFAULT = 0, PRODUCT_EBE, PRODUCT_ASSEMBLED };
int product_resolve(int product, int precond);

/* Newton's matrices: fresh, the element matrices at every Newton iterate (full Newton);
 * kept, a correction is solved with those of the last evaluation (the iterate before, or
 * the last one of the previous increment) where they are as good: when the residual is
 * already inside NEWTON TOL and only the correction test is left, and at the predictor of
 * an increment after one that took a single Newton solve (a settled structure) when its
 * residual is within TANGENT_KEPT_BAND tolerances; auto (the default), kept's two cases
 * only where no Gauss point (taut, wrinkled, slack) and no tension-only cable on any rank
 * has changed state since those matrices were formed, fresh otherwise. Same residual, same
 * convergence test. */
enum { TANGENT_DEFAULT = 0, TANGENT_FRESH, TANGENT_KEPT, TANGENT_AUTO };
#define TANGENT_KEPT_BAND 10.0

/* The mass matrix of membranes and cables in dynamic steps: lumped (row sums, diagonal per
 * node; the default) or consistent (the element matrices of the shape functions, applied
 * element by element; payload masses are points either way). */
enum { MASS_DEFAULT = 0, MASS_LUMPED, MASS_CONSISTENT };

/* The Krylov method of Newton's linear solves: GMRES(RESTART) (the study's), or
 * preconditioned conjugate gradients (cg.h), the default with the symmetric preconditioners
 * (jacobi, bjacobi): K_eff of these scenes is symmetric but for the follower-pressure and drag
 * load stiffness, and a solve whose CG breaks down is solved again by GMRES (docs/SOLVER.md).
 * krylov_resolve decides the default from the preconditioner. */
enum { KRYLOV_DEFAULT = 0, KRYLOV_GMRES, KRYLOV_CG };
int krylov_resolve(int krylov, int precond);

/* *SOLVER values; a field < 0 (or PRECOND_DEFAULT, FORCING_DEFAULT, PREDICT_DEFAULT, PRODUCT_DEFAULT, GLOB_DEFAULT,
 * TANGENT_DEFAULT) means
 * "not given here". */
typedef struct {
  real newton_tol;
  int max_iter;
  real gmres_tol;
  int restart;
  int max_gmres;
  int precond;
  int forcing;
  int predictor;
  int product;
  int globalization;
  int tangent;
  int mass;
  int krylov;
} solver_opts;

/* The *SOLVER choices, one row each: the deck parameter, the `parasol run` option (NULL: deck
 * only), the names by enum value (index 0, "default", is "not given" and no name one can
 * give), the lists the deck's and the command line's errors offer, the solver_opts field,
 * the run header's label with its text per value (label NULL: not on the header's line), and
 * the timing record's JSON key (NULL: not recorded). The deck reader, the command line, the
 * run header and the timing record all come from this table (model.c). */
typedef struct {
  const char *param;          /* "PRECONDITIONER" */
  const char *option;         /* "--precond" */
  const char *const *names;   /* "default", "jacobi", ... (lower case; matched in any case) */
  int nnames;
  const char *deck_list;      /* "JACOBI, BJACOBI, TWOLEVEL or AMG" */
  const char *option_list;    /* "jacobi, bjacobi, twolevel or amg" */
  size_t field;               /* offsetof(solver_opts, precond) */
  const char *label;          /* "preconditioner" */
  const char *const *shown;   /* the header's text per value; NULL: the names */
  const char *json;           /* "precond": the key of the timing JSON (NULL: not there) */
} solver_choice;
enum { SOLVER_PRECOND, SOLVER_FORCING, SOLVER_PREDICTOR, SOLVER_PRODUCT, SOLVER_GLOBALIZATION,
       SOLVER_TANGENT, SOLVER_MASS, SOLVER_KRYLOV, SOLVER_NCHOICE };
extern const solver_choice solver_choices[SOLVER_NCHOICE];
/* The value of a name, any case; 0 if it is none of c's. */
int solver_choice_value(const solver_choice *c, const char *name);
/* The name of value v ("default" for 0 or a value out of range). */
const char *solver_choice_name(const solver_choice *c, int v);
/* The field of o that c sets, and its value. */
static inline int *solver_choice_field(solver_opts *o, const solver_choice *c)
{
  return (int *)(void *)((char *)o + c->field);
}
static inline int solver_choice_get(const solver_opts *o, const solver_choice *c)
{
  return *(const int *)(const void *)((const char *)o + c->field);
}

/* The largest GMRES restart (*SOLVER, RESTART=): GMRES(m) keeps m + 1 basis vectors per rank */
#define SOLVER_RESTART_MAX 1000

/* The numeric *SOLVER values, one row each (the deck reads them in this order): the deck
 * parameter, the solver_opts field, int or real, the accepted range (integers lo..hi; reals
 * lo < v, and v < hi where hi > 0), the words of a real's range error, and the default.
 * The deck reader and model_solver_opts come from this table (model.c); they have no
 * command-line option, header word or JSON key. */
typedef struct {
  const char *param;          /* "NEWTON TOL" */
  size_t field;               /* offsetof(solver_opts, newton_tol) */
  int integer;                /* 1: an int field; 0: a real one */
  real lo, hi;                /* the range (above) */
  const char *range;          /* reals: "must be > 0" */
  real def;                   /* the default */
} solver_value;
enum { SOLVER_NEWTON_TOL, SOLVER_GMRES_TOL, SOLVER_MAX_ITER, SOLVER_RESTART, SOLVER_MAX_GMRES, SOLVER_NVALUE };
extern const solver_value solver_values[SOLVER_NVALUE];
/* The field of o that v sets (an int or a real, v->integer says which). */
static inline void *solver_value_field(solver_opts *o, const solver_value *v) { return (char *)o + v->field; }
static inline const void *solver_value_cfield(const solver_opts *o, const solver_value *v)
{
  return (const char *)o + v->field;
}

typedef struct {
  int nset;       /* index into model.nsets */
  int freq;       /* every freq increments (>= 1); 0 when interval is given */
  real interval;  /* TIME INTERVAL=: print at multiples of it in step time (0: by freq) */
  int rf;         /* the data line asks for RF (reaction forces) */
  int u;          /* the data line asks for U (displacements) */
  int line;       /* deck line of the *NODE PRINT */
} node_print;

enum { STEP_DYNAMIC = 0, STEP_STATIC };

typedef struct {
  int kind;
  int line;                 /* deck line of *STEP */
  real alpha;               /* HHT alpha (dynamic), 0 = Newmark */
  real dt, total;           /* time increment (initial for automatic increments), step time */
  int direct;               /* DIRECT: fixed increments (cut back and grown back to dt only on
                             * Newton failure); otherwise automatic increments */
  real dt_min, dt_max;      /* automatic increments: bounds (3rd/4th data fields; 0: defaults,
                             * step_dt_bounds) */
  real err_tol;             /* *DYNAMIC, ERROR TOL=: local error tolerance of automatic increments
                             * (0: STEP_ERROR_TOL_DEFAULT) */
  int newton_target;        /* *DYNAMIC, NEWTON TARGET=: Newton iterations an automatic increment
                             * aims at (0: STEP_NEWTON_TARGET_DEFAULT) */
  int max_inc;              /* *STEP, INC=: the most increments the deck allows (0: not given);
                             * read and kept, not enforced (docs/INPUT.md *STEP) */
  solver_opts solver;
  gidx nbc; bc *bcs;        /* expanded: one entry per node and dof */
  gidx ncload; cload *cloads;
  int ndload; dload *dloads;
  int output_freq;          /* *OUTPUT, FREQUENCY=n; 0: no frames (or by interval) */
  real output_interval;     /* *OUTPUT, TIME INTERVAL=x (0: by frequency) */
  int nprint; node_print *prints;
} step;

/* Local error tolerance of automatic dynamic increments (docs/THEORY.md "Automatic increments") */
#define STEP_ERROR_TOL_DEFAULT 1e-2
/* Newton iterations an automatic dynamic increment aims at: one that took more makes the next
 * one smaller by target/iterations (docs/THEORY.md "Automatic increments") */
#define STEP_NEWTON_TARGET_DEFAULT 3
/* The correction part of Newton's test in an automatic dynamic increment: |du| within the
 * looser of NEWTON TOL and this fraction of ERROR TOL times the increment |u1 - u0| (the
 * residual part stays NEWTON TOL; docs/THEORY.md "Automatic increments") */
#define NEWTON_CORRECTION_FRACTION 0.02
/* The bounds of automatic increments in force for step st: dt_min (default min(dt, 1e-5 total)),
 * dt_max (default total) */
void step_dt_bounds(const step *st, real *dt_min, real *dt_max);

typedef struct {
  char path[512];           /* the deck file, for messages */
  char heading[256];

  gidx nnode;
  gidx *node_id;            /* deck id per node */
  real *X;                  /* 3*nnode reference coordinates */

  gidx nelem;
  gidx *elem_id;            /* deck id per element */
  int *etype;               /* ELEM_* (kernels/kernel.h) */
  gidx *eptr, *eind;        /* CSR connectivity: nodes of element e are eind[eptr[e] .. eptr[e+1]) */
  int *esec;                /* section index per element */
  real *sigma0;             /* isotropic membrane prestress per element (0 if none) */

  int nmat; material *mats;
  int nsec; section *secs;
  int nnset; set *nsets;
  int nelset; set *elsets;
  int namp; amplitude *amps;

  gidx nbc; bc *bcs;        /* model-level *BOUNDARY: apply to every step */
  gidx niv; bc *init_vel;   /* *INITIAL CONDITIONS, TYPE=VELOCITY (value = velocity) */
  solver_opts solver;       /* model-level *SOLVER */
  int output_freq;          /* model-level *OUTPUT (steps may override) */
  real output_interval;     /* model-level *OUTPUT, TIME INTERVAL= */
  int nprint; node_print *prints; /* model-level *NODE PRINT */

  int nstep; step *steps;

  gidx *node_order, *elem_order; /* indices sorted by deck id (model_build_maps) */
} model;

void model_init(model *m);
void model_destroy(model *m);

/* Lookups (case-insensitive names). Return index or -1. */
int model_find_nset(const model *m, const char *name);
int model_find_elset(const model *m, const char *name);
int model_find_material(const model *m, const char *name);
int model_find_amplitude(const model *m, const char *name);
/* Node / element index from deck id, or -1 (binary search over a sorted id map built by
 * model_build_maps; call it once after the nodes/elements are final). */
void model_build_maps(model *m);
gidx model_node_index(const model *m, gidx id);
gidx model_elem_index(const model *m, gidx id);

/* Amplitude value at time t (amp < 0: 1). */
real model_amplitude(const model *m, int amp, real t);

/* Effective solver options of step s: the step's values, else the model's, else defaults
 * (model.c's table: Newton tol 1e-6, 20 iterations, GMRES tol 1e-6 relative, restart 30, at
 * most 2000 GMRES iterations (200 with amg), preconditioner bjacobi, forcing EW, Newmark
 * predictor, tangent FRESH, lumped mass; the reasons in model.c and docs/SOLVER.md). */
solver_opts model_solver_opts(const model *m, int s);

/* Count of elements of each type (counts[ELEM_NTYPES]). */
void model_type_counts(const model *m, gidx *counts);

#endif

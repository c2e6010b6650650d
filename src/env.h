/* env.h: the PARASOL_* environment switches (docs/ENVIRONMENT.md), read once at start-up
 * (env_read, the first thing main does) into one struct that the solver reads instead of the
 * environment. Tuning switches keep the text the environment gave (NULL: unset), parsed where
 * they are used; the test hooks come from PARASOL_TEST_HOOKS alone, so that no ordinary
 * setting can fire one. */
#ifndef PARASOL_ENV_H
#define PARASOL_ENV_H

typedef struct {
  /* BoomerAMG and its alternatives (amg_opts_default, docs/SOLVER.md) */
  const char *amg_coarsen, *amg_kind, *amg_rebuild, *amg_nodal, *amg_strong, *amg_grow,
             *amg_slack, *amg_relax, *amg_relax_down, *amg_relax_up, *amg_sweeps, *amg_cheby,
             *amg_smooth, *amg_smooth_levels, *amg_cycle, *amg_ctype, *amg_interp,
             *amg_ilu_type, *amg_ilu_level, *amg_agg, *amg_pmax, *amg_cap, *amg_probe,
             *amg_print, *amg_dump;
  /* the coarse space of `twolevel` (docs/SOLVER.md) */
  const char *coarse_nodes, *coarse_modes, *coarse_cycle, *coarse_rebuild;
  /* VTK frames (docs/OUTPUT.md) */
  const char *vtk_zlib, *vtk_ascii;
  /* the GMRES product's exchange (docs/SOLVER.md "One exchange per product") */
  const char *exchange, *sum_direct;
  /* the SMPI build's warm element passes (docs/ENVIRONMENT.md) */
  const char *smpi_warm;
  int trace_newton;            /* PARASOL_TRACE_NEWTON set: one line per Newton iteration */
  /* test hooks (PARASOL_TEST_HOOKS=hook[,hook...]) */
  long long kill_after;        /* kill-after=N: SIGKILL after N increments; -1: off */
  int inject_rank;             /* inject-inverted=R:I: rank R reports an inverted element */
  long long inject_inc;        /*   at global increment I; inject_rank -1: off */
  int cg_breakdown;            /* cg-breakdown: every CG solve is taken as broken down (GMRES redoes it) */
} ps_env;

/* (Re)read the environment into the struct env() returns. Returns 0, or PS_EINPUT with a
 * message when PARASOL_TEST_HOOKS does not parse (the hooks are then all off). */
int env_read(void);
/* The switches; read on first use when env_read has not run (library callers, tests). */
const ps_env *env(void);
/* An on/off switch's text: on when set, non-empty and not "0" (PARASOL_VTK_ASCII, PARASOL_SMPI_WARM). */
int env_on(const char *v);

#endif

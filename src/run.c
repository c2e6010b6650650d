/* run.c: `parasol run` — parse options, read and distribute the deck, partition,
 * decompose, run the steps, report. A library function so tests drive it in-process. */
#include "run.h"
#include "deck.h"
#include "decomp.h"
#include "distribute.h"
#include "error.h"
#include "fsutil.h"
#include "model.h"
#include "solver.h"
#include "timing.h"
#include "topo.h"
#include "balance.h"

#include <mpi.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct {
  const char *deck, *out, *balance, *timing_json, *restart, *weights;
  int threads, bind, quiet, checkpoint_every, progress;
  solver_opts cli;   /* the *SOLVER choices the options gave (0: not given; only those fields) */
} run_args;

static int rank_of(void) { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }

/* mkdir -p of the directory that holds path (as --out's is made): 0, or -1. */
static int make_parent_dirs(const char *path)
{
  char dir[4096];
  snprintf(dir, sizeof dir, "%s", path);
  char *slash = strrchr(dir, '/');
  if (!slash || slash == dir) return 0;
  *slash = '\0';
  return ps_mkdir_p(dir, 0) == 0 ? 0 : -1;
}

/* Can a file be written at path? An existing file must be writable, a new one needs a
 * writable directory. Checked before the run so that a long run does not end in a
 * "cannot write" (nothing but the directory is created here). */
static int writable_path(const char *path)
{
  if (access(path, F_OK) == 0) return access(path, W_OK) == 0;
  char dir[4096];
  snprintf(dir, sizeof dir, "%s", path);
  char *slash = strrchr(dir, '/');
  if (!slash) return access(".", W_OK | X_OK) == 0;
  if (slash == dir) slash[1] = '\0'; else *slash = '\0';
  return access(dir, W_OK | X_OK) == 0;
}

/* Ranks of this job on this node (MPI_COMM_TYPE_SHARED): what the topology summary and
 * the oversubscription warning must compare with the node's cores. */
static int ranks_on_node(MPI_Comm comm)
{
  MPI_Comm node;
  int n = 1;
  if (MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node) == MPI_SUCCESS) {
    MPI_Comm_size(node, &n);
    MPI_Comm_free(&node);
  }
  return n;
}

/* Every rank parses the same argv, so every rank reaches the same verdict. */
static int parse_int_in(const char *opt, const char *v, int lo, int hi, int *out)
{
  char *end;
  long x = v ? strtol(v, &end, 10) : 0;
  if (!v || *v == '\0' || *end != '\0' || x < lo || x > hi) {
    if (hi < 1000000000)
      return ps_error(PS_EUSAGE, "%s needs an integer in %d..%d, got '%.40s'", opt, lo, hi, v ? v : "");
    return ps_error(PS_EUSAGE, "%s needs an integer >= %d, got '%.40s'", opt, lo, v ? v : "");
  }
  *out = (int)x;
  return PS_OK;
}
static int parse_int(const char *opt, const char *v, int lo, int *out)
{
  return parse_int_in(opt, v, lo, 1000000000, out);
}

/* --threads: OpenMP threads per rank; more than any node has cores is a typo, and the
 * runtime would try to create them all */
#define RUN_MAX_THREADS 4096
/* --out: the output file names (history-SET.csv with an 80-character set name, frames/,
 * checkpoint-NNNNNNNN.bin.tmp) are added to it in 1024-byte path buffers */
#define RUN_MAX_OUT 900
/* --timing-json, --restart, --weights: checked whole against the filesystem's limit */
#define RUN_MAX_PATH 4000

static int check_path_len(const char *opt, const char *v, size_t max)
{
  size_t n = strlen(v);
  if (n == 0) return ps_error(PS_EUSAGE, "%s needs a path, got an empty one", opt);
  if (n > max) return ps_error(PS_EINPUT, "%s: the path has %zu characters; at most %zu", opt, n, max);
  return PS_OK;
}

/* The *SOLVER choice that option o sets (solver_choices), or NULL. */
static const solver_choice *choice_option(const char *o)
{
  for (int c = 0; c < SOLVER_NCHOICE; c++)
    if (solver_choices[c].option && !strcmp(o, solver_choices[c].option)) return &solver_choices[c];
  return NULL;
}

/* Option c's value v into its field of a->cli, or "unknown OPT 'v' (choices)" (the
 * preconditioner's message names it, as it always has). */
static int parse_choice(const solver_choice *c, const char *v, run_args *a)
{
  int e = solver_choice_value(c, v);
  if (!e && c == &solver_choices[SOLVER_PRECOND])
    return ps_error(PS_EUSAGE, "unknown preconditioner '%s' (%s)", v, c->option_list);
  if (!e) return ps_error(PS_EUSAGE, "unknown %s '%s' (%s)", c->option, v, c->option_list);
  *solver_choice_field(&a->cli, c) = e;
  return PS_OK;
}

static int parse_run(int argc, char **argv, run_args *a)
{
  memset(a, 0, sizeof *a);
  a->out = "out";
  a->balance = "weighted";
  for (int i = 0; i < argc; i++) {
    const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    const solver_choice *c;
#define NEEDV() do { if (!v) return ps_error(PS_EUSAGE, "option %s needs a value", o); i++; } while (0)
    if (!strcmp(o, "--out")) { NEEDV(); CALL(check_path_len(o, v, RUN_MAX_OUT)); a->out = v; }
    else if (!strcmp(o, "--balance")) { NEEDV(); a->balance = v; }
    else if (!strcmp(o, "--threads")) { NEEDV(); CALL(parse_int_in(o, v, 1, RUN_MAX_THREADS, &a->threads)); }
    else if (!strcmp(o, "--bind")) a->bind = 1;
    else if (!strcmp(o, "--timing-json")) { NEEDV(); CALL(check_path_len(o, v, RUN_MAX_PATH)); a->timing_json = v; }
    else if (!strcmp(o, "--checkpoint-every")) { NEEDV(); CALL(parse_int(o, v, 1, &a->checkpoint_every)); }
    else if (!strcmp(o, "--restart")) { NEEDV(); CALL(check_path_len(o, v, RUN_MAX_PATH)); a->restart = v; }
    else if (!strcmp(o, "--weights")) { NEEDV(); CALL(check_path_len(o, v, RUN_MAX_PATH)); a->weights = v; }
    else if (!strcmp(o, "--quiet")) a->quiet = 1;
    else if (!strcmp(o, "--progress")) a->progress = 1;
    else if ((c = choice_option(o))) { NEEDV(); CALL(parse_choice(c, v, a)); }
    else if (o[0] == '-') return ps_error(PS_EUSAGE, "unknown option '%s'", o);
    else if (!a->deck) a->deck = o;
    else return ps_error(PS_EUSAGE, "more than one deck given ('%s' and '%s')", a->deck, o);
#undef NEEDV
  }
  if (!a->deck) return ps_error(PS_EUSAGE, "run needs a deck file");
  return PS_OK;
}

/* Rank 0 reads; the verdict and the message are shared so all ranks exit together. */
static int read_and_share(MPI_Comm comm, const char *path, model *m)
{
  int rank = rank_of(), st = PS_OK;
  model_init(m);
  if (rank == 0) st = deck_read(path, m);
  MPI_Bcast(&st, 1, MPI_INT, 0, comm);
  if (st) return st;
  if (rank == 0 && !m->sigma0) m->sigma0 = ps_calloc((size_t)m->nelem + 1, sizeof(real));
  distribute_model(comm, m);
  return PS_OK;
}

/* so: the first step's solver options; the choices with a label follow the balance, in
 * table order. */
static void print_header(const model *m, const run_args *a, const solver_opts *so, int nranks, int nthreads,
                         const char *topoline, const char *warn, const char *bindnote)
{
  gidx cnt[ELEM_NTYPES];
  model_type_counts(m, cnt);
  printf("parasol %s — %s\n", PARASOL_VERSION, a->deck);
  printf("  ranks x threads: %d x %d   balance: %s", nranks, nthreads, a->balance);
  for (int k = 0; k < SOLVER_NCHOICE; k++) {
    const solver_choice *c = &solver_choices[k];
    if (!c->label) continue;
    const int v = solver_choice_get(so, c);
    printf("   %s: %s", c->label, c->shown && v > 0 && v < c->nnames ? c->shown[v] : solver_choice_name(c, v));
  }
  printf("\n");
  if (so->mass == MASS_CONSISTENT) printf("  mass: consistent (membranes and cables)\n");
  printf("  %s\n", topoline);
  if (bindnote[0]) printf("  %s\n", bindnote);
  /* topo_warning's text starts with "warning: " itself */
  if (warn && warn[0]) printf("  %s%s\n", strncmp(warn, "warning:", 8) ? "warning: " : "", warn);
  /* the types the model has (all five of the first-order ones and M3D9 always, as before) */
  char types[256] = "";
  for (int t = 0, n = 0; t < ELEM_NTYPES; t++)
    if (cnt[t] || (t != ELEM_M3D6 && t != ELEM_M3D8))
      n += snprintf(types + n, sizeof types - (size_t)n, "%s%s %lld", n ? ", " : "", kernel_name(t), (long long)cnt[t]);
  printf("  model: %lld nodes, %lld elements (%s), %lld equations, %d step%s\n",
         (long long)m->nnode, (long long)m->nelem, types, 3 * (long long)m->nnode, m->nstep, m->nstep == 1 ? "" : "s");
  fflush(stdout);
}

/* The SMPI build's limits: one thread per rank, no --bind, no AMG (no-op elsewhere). */
static int check_build_limits(run_args *a)
{
#ifdef PARASOL_SMPI
  /* SimGrid SMPI: the ranks are contexts of one host process, so one thread each, no
   * binding (it would bind the simulator), no hypre (amg_none.c) */
  if (a->threads > 1 || a->bind)
    return ps_error(PS_EUSAGE, "this parasol is built for SimGrid SMPI (make smpi): one thread per rank, no --bind");
  if (a->cli.precond == PRECOND_AMG)
    return ps_error(PS_EUSAGE, "this parasol is built for SimGrid SMPI (make smpi), without hypre: no --precond amg "
                               "(jacobi, bjacobi or twolevel)");
  a->threads = 1;
#else
  (void)a;
#endif
  return PS_OK;
}

/* --timing-json's file can be written (rank 0 makes its directory and checks; all share
 * the verdict), so that a long run does not end in a "cannot write". */
static int check_timing_json(MPI_Comm comm, int rank, const run_args *a)
{
  if (!a->timing_json) return PS_OK;
  int ok = rank == 0 ? make_parent_dirs(a->timing_json) == 0 && writable_path(a->timing_json) : 1;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) return ps_error(PS_EINPUT, "--timing-json %s: cannot be written (its directory cannot be made or is read-only, or the file is read-only)", a->timing_json);
  return PS_OK;
}

/* The threads, the binding and the header's topology lines of this rank. */
typedef struct {
  int nthreads, bound;
  char topoline[512], warn[512], bindnote[512];
} run_env;

/* Threads per rank (--threads, else the topology's default), bound with --bind, and the
 * topology summary and oversubscription warning for the header; no topology: unbound. */
static void setup_threads(MPI_Comm comm, const run_args *a, run_env *env)
{
  *env = (run_env){0, 0, "topology: unavailable", "", ""};
  const int node_ranks = ranks_on_node(comm);
  topo *tp = NULL;
  if (topo_create(&tp, NULL) != PS_OK) tp = NULL;   /* no topology: carry on unbound */
  env->nthreads = a->threads > 0 ? a->threads : (tp ? topo_default_threads(tp) : 1);
  omp_set_num_threads(env->nthreads);
  if (tp) {
    if (a->bind) env->bound = topo_bind_threads(tp, env->nthreads, env->bindnote, sizeof env->bindnote) > 0;
    topo_summary(tp, node_ranks, env->nthreads, env->bound, env->topoline, sizeof env->topoline);
    topo_warning(tp, node_ranks, env->nthreads, env->warn, sizeof env->warn);
  }
#ifndef PARASOL_SMPI
  /* one thread on a core of its own on every rank: the sub-phases and the waits on the wall
   * clock (timing.c, "The fine clock"); PARASOL_TIMING_CPU=exact keeps the CPU clock */
  const char *tc = getenv("PARASOL_TIMING_CPU");
  int fine = tp && env->nthreads == 1 && !env->warn[0] && !(tc && !strcmp(tc, "exact"));
  MPI_Allreduce(MPI_IN_PLACE, &fine, 1, MPI_INT, MPI_MIN, comm);
  timing_fine_clock(fine);
#endif
  topo_destroy(&tp);
}

/* The balance weights: the defaults, or with --weights or --balance calibrated the file
 * rank 0 reads, shared with every rank. */
static int share_weights(MPI_Comm comm, int rank, const run_args *a, balance_weights *w)
{
  balance_weights_default(w);
  if (a->weights || !strcmp(a->balance, "calibrated")) {
    int st = rank == 0 ? balance_weights_read(a->weights, w) : PS_OK;
    MPI_Bcast(&st, 1, MPI_INT, 0, comm);
    if (st) return st;
    MPI_Bcast(w, (int)sizeof *w, MPI_BYTE, 0, comm);
  }
  return PS_OK;
}

/* Rank 0 partitions the elements (part[nelem]) and assigns the node owners (owner[nnode]);
 * the verdict and both arrays are shared. The caller frees them. */
static int share_partition(MPI_Comm comm, int rank, int nranks, const model *m, const char *strategy,
                           const balance_weights *w, int **part_out, int **owner_out)
{
  int st = PS_OK;
  int *part = ps_malloc((size_t)(m->nelem + 1) * sizeof *part);
  int *owner = ps_malloc((size_t)(m->nnode + 1) * sizeof *owner);
  if (rank == 0) {
    st = balance_partition(m, strategy, nranks, w, part);
    if (!st) balance_node_owners(m, part, nranks, owner);
  }
  MPI_Bcast(&st, 1, MPI_INT, 0, comm);
  if (st) { free(part); free(owner); return st; }
  MPI_Bcast(part, (int)m->nelem, MPI_INT, 0, comm);
  MPI_Bcast(owner, (int)m->nnode, MPI_INT, 0, comm);
  *part_out = part;
  *owner_out = owner;
  return PS_OK;
}

/* This rank's share of the balance cost model (the report's predicted share), -1 when the
 * model costs nothing. */
static double predicted_share(const model *m, const balance_weights *w, const int *part, int rank)
{
  double cost_me = 0, cost_all = 0;
  for (gidx e = 0; e < m->nelem; e++) {
    double c = balance_elem_cost(m, w, e);
    cost_all += c;
    if (part[e] == rank) cost_me += c;
  }
  return cost_all > 0 ? cost_me / cost_all : -1;
}

/* Under PH_SETUP: the deck read and shared, the weights, the partition (part, owner: the
 * caller frees them) and this rank's predicted share. */
static int setup_partition(MPI_Comm comm, int rank, int nranks, const run_args *a, model *m,
                           int **part, int **owner, double *share)
{
  CALL(read_and_share(comm, a->deck, m));
  int st = PS_OK;
  balance_weights w;
  if (m->nelem < nranks)
    st = ps_error(PS_EINPUT, "%s: cannot split %lld elements over %d ranks (use at most %lld ranks)", a->deck,
                  (long long)m->nelem, nranks, (long long)m->nelem);
  if (!st) st = share_weights(comm, rank, a, &w);
  if (!st) st = share_partition(comm, rank, nranks, m, a->balance, &w, part, owner);
  if (st) { model_destroy(m); return st; }
  *share = predicted_share(m, &w, *part, rank);
  return PS_OK;
}

/* Set-up: timing reset and PH_TOTAL started (left running on success; a failure stops it),
 * then under PH_SETUP the model and partition, and under PH_COMM_SETUP this rank's part. */
static int setup_model(MPI_Comm comm, int rank, int nranks, const run_args *a, model *m, decomp **d,
                       double *share)
{
  timing_reset();
  timing_start(PH_TOTAL);
  timing_start(PH_SETUP);
  int *part = NULL, *owner = NULL;
  int st = setup_partition(comm, rank, nranks, a, m, &part, &owner, share);
  timing_stop(PH_SETUP);
  if (st) { timing_stop(PH_TOTAL); return st; }

  timing_start(PH_COMM_SETUP);
  *d = NULL;
  st = decomp_create(comm, m, part, owner, d);
  timing_stop(PH_COMM_SETUP);
  free(part); free(owner);
  if (st) { timing_stop(PH_TOTAL); model_destroy(m); return st; }
  return PS_OK;
}

/* The timing report's run parameters: ranks, threads, model size, first increment, the
 * first step's solver choices (so0) that have a JSON key. */
static void fill_timing_info(const model *m, const run_args *a, const run_env *env, const solver_opts *so0,
                             int nranks, long long increments, double share, timing_info *ti)
{
  gidx cnt[ELEM_NTYPES];
  model_type_counts(m, cnt);
  *ti = (timing_info){nranks, env->nthreads, env->bound, a->balance, a->deck,
                      (long long)m->nnode, (long long)m->nelem, 3 * (long long)m->nnode,
                      {(long long)cnt[0], (long long)cnt[1], (long long)cnt[2], (long long)cnt[3], (long long)cnt[4],
                       (long long)cnt[5], (long long)cnt[6]},
                      m->nstep ? m->steps[0].dt : 0, increments,
                      share, 0, {{0}}};
  for (int c = 0; c < SOLVER_NCHOICE && ti->nsolver < TIMING_MAX_SOLVER; c++)
    if (solver_choices[c].json)
      ti->solver[ti->nsolver++] = (timing_kv){solver_choices[c].json,
                                              solver_choice_name(&solver_choices[c], solver_choice_get(so0, &solver_choices[c]))};
}

/* The run's closing lines: the verification and the figure of merit (rank 0 wall). */
static void print_verification(const solver_summary *sum, int nranks)
{
  double tot = timing_wall(PH_TOTAL);
  printf("verification: %lld increments, %lld Newton iterations, %lld GMRES iterations, %lld cut-backs, last relative residual %.3e\n",
         sum->increments, sum->newton, sum->gmres, sum->cutbacks, sum->final_residual);
  printf("figure of merit: %.4g element evaluations per second (rank 0 wall)\n",
         tot > 0 ? sum->elem_evals * nranks / tot : 0.0);
}

/* The timing table and JSON and the closing lines, for a run that got as far as its first
 * Newton iteration (st: the run's status); returns the report's status. */
static int report_run(const model *m, const decomp *d, const run_args *a, const run_env *env,
                      const solver_opts *so0, const solver_summary *sum, int st, int rank, int nranks,
                      double share)
{
  timing_info ti;
  fill_timing_info(m, a, env, so0, nranks, sum->increments, share, &ti);
  timing_count(CNT_MESSAGES, (double)d->trace->messages);
  timing_count(CNT_BYTES, (double)d->trace->bytes);
  /* a run that failed before its first Newton iteration (a checkpoint that cannot be read)
   * has nothing to report: no table, no JSON, just the error */
  const int ran = !(st && sum->increments == 0 && sum->newton == 0);
  int tr = ran ? timing_report(&ti, (rank == 0 && !a->quiet) ? stdout : NULL, a->timing_json) : 0;
  if (ran && rank == 0 && !a->quiet) print_verification(sum, nranks);
  return tr;
}

int run_command(int argc, char **argv)
{
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = rank_of(), nranks;
  MPI_Comm_size(comm, &nranks);
  run_args a;
  CALL(parse_run(argc, argv, &a));
  CALL(check_build_limits(&a));
  CALL(check_timing_json(comm, rank, &a));
  run_env env;
  setup_threads(comm, &a, &env);

  model m;
  decomp *d = NULL;
  double share = -1;
  CALL(setup_model(comm, rank, nranks, &a, &m, &d, &share));
  solver_opts_run so = {a.out, a.quiet, a.progress ? 2 : (!a.quiet && isatty(STDERR_FILENO)), a.cli.precond,
                        a.checkpoint_every, a.restart, 10, a.cli.forcing, a.cli.product, a.cli.tangent, a.cli.mass,
                        a.cli.krylov};
  /* the first step's preconditioner, forcing and product, for the header and the timing report */
  const solver_opts so0 = solver_step_opts(&m, 0, &so);
  timing_start(PH_IO);
  if (rank == 0 && !a.quiet)
    print_header(&m, &a, &so0, nranks, env.nthreads, env.topoline, env.warn, env.bindnote);
  timing_stop(PH_IO);

  solver_summary sum;
  int st = solver_run(comm, &m, d, &so, &sum);
  char failmsg[4096] = "";
  if (st) snprintf(failmsg, sizeof failmsg, "%s", ps_errmsg());
  timing_stop(PH_TOTAL);

  int tr = report_run(&m, d, &a, &env, &so0, &sum, st, rank, nranks, share);
  decomp_destroy(&d);
  model_destroy(&m);
  if (st) { ps_error(st, "%s", failmsg); return st; }
  return tr;
}

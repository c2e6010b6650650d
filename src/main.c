/* main.c: the command line — parasol run | gen | partition | calibrate (DESIGN §9).
 * Conventions: every command answers --help and -h (its usage, exit 0); --opt=value is
 * --opt value; a command line that does not parse prints the message and the command's
 * usage and exits PS_EXIT_USAGE. Exit codes: 0 success, 1 bad input (deck, unreadable or
 * unwritable file), 2 numerical failure (with the step and the reason), 64 usage. */
#include "amg.h"
#include "deck.h"
#include "env.h"
#include "error.h"
#include "model.h"
#include "run.h"
#include "types.h"
#include "scenes/scenes.h"
#include "balance.h"
#include "calibrate.h"

#ifndef PARASOL_SMPI
#include <HYPRE_utilities.h>
#endif
#include <hwloc.h>
#include <metis.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the build's commit and flags (Makefile: git describe, "unknown" outside a git checkout) */
#ifndef PARASOL_COMMIT
#define PARASOL_COMMIT "unknown"
#endif
#ifndef PARASOL_CFLAGS
#define PARASOL_CFLAGS "unknown"
#endif
#ifndef PARASOL_CC
#define PARASOL_CC "cc"
#endif

#define PS_EXIT_USAGE 64   /* sysexits.h's EX_USAGE: 1 and 2 are taken by bad input and numerics */

static const char *exit_codes =
  "Exit codes: 0 success; 1 bad input (a deck error FILE:LINE: message, an unreadable or\n"
  "  unwritable file); 2 numerical failure (the step, time and reason; the last converged state\n"
  "  is written as a checkpoint); 64 usage error (the command line; the usage is printed).\n";

static const char *usage_main =
  "usage: parasol COMMAND [options]      (parasol COMMAND --help: one command's options)\n"
  "  parasol run DECK [options]          run the deck's steps (docs/INPUT.md, docs/OUTPUT.md)\n"
  "  parasol gen SCENE [--key value ...] > deck.inp\n"
  "                                      write a scene's deck (docs/SCENES.md; scenes below)\n"
  "  parasol partition DECK --parts LIST [--strategy NAME|all] [--csv] [--weights FILE]\n"
  "  parasol calibrate [--out FILE] [--seconds S]\n"
  "  parasol --help | -h | --version\n"
  "Options are --opt value or --opt=value. Under MPI: mpirun -np P build/parasol run DECK ...\n";

static const char *usage_run =
  "usage: parasol run DECK [options]\n"
  "  --out DIR             output directory, made with its parents (default out)\n"
  "  --threads N           OpenMP threads per rank, 1..4096 (default: the cores per rank)\n"
  "  --bind                bind each thread to a core (hwloc)\n"
  "  --balance STRATEGY    block|metis|weighted|multi|calibrated|rcb|sfc|whole (default weighted)\n"
  "  --weights FILE        element costs (parasol calibrate; default ~/.cache/parasol/weights)\n"
  "  --precond NAME        jacobi|bjacobi|twolevel|amg (default: the deck's, else bjacobi)\n"
  "  --forcing NAME        ew|fixed GMRES tolerances (default: the deck's, else ew)\n"
  "  --product NAME        ebe|assembled GMRES operator (default: the deck's, else by --precond)\n"
  "  --tangent NAME        fresh|kept|auto Newton matrices (default: the deck's, else auto)\n"
  "  --mass NAME           lumped|consistent (default: the deck's, else lumped)\n"
  "  --krylov NAME         cg|gmres linear solver (default: the deck's, else cg with\n"
  "                        jacobi and bjacobi, gmres with amg and twolevel)\n"
  "  --checkpoint-every N  write a checkpoint every N increments\n"
  "  --restart FILE        resume from a checkpoint (same deck and --out; any rank count)\n"
  "  --timing-json FILE    the timing record as JSON (its directory made like --out's)\n"
  "  --progress            one progress line per increment on stderr (default: one line\n"
  "                        rewritten in place when stderr is a terminal)\n"
  "  --quiet               no header, progress, timing table or verification lines\n"
  "  --help, -h            this text\n";

static const char *usage_gen =
  "usage: parasol gen SCENE [--key value ...] > deck.inp\n"
  "       parasol gen SCENE --help     (that scene's keys)\n"
  "Scenes, their keys and defaults (docs/SCENES.md):\n";

static const char *usage_partition =
  "usage: parasol partition DECK --parts LIST [--strategy NAME|all] [--csv] [--weights FILE]\n"
  "  --parts LIST          part counts, comma-separated, each in 1..1000000 (required)\n"
  "  --strategy NAME|all   block|metis|weighted|multi|calibrated|rcb|sfc|whole, or all (default all)\n"
  "  --csv                 one CSV row per strategy and part count instead of the table\n"
  "  --weights FILE        element costs (default ~/.cache/parasol/weights)\n"
  "  --help, -h            this text\n";

static const char *usage_calibrate =
  "usage: parasol calibrate [--out FILE] [--seconds S]\n"
  "  --out FILE            where the weights go (default $XDG_CACHE_HOME/parasol/weights,\n"
  "                        else ~/.cache/parasol/weights)\n"
  "  --seconds S           measuring time, in (0, 3600) (default 2)\n"
  "  --help, -h            this text\n";

static void print_usage(FILE *f, const char *usage, int scenes)
{
  fputs(usage, f);
  if (scenes) scene_list(f);
  fputs(exit_codes, f);
}

static int rank_of(void) { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }

static int cmd_gen(int argc, char **argv)
{
  if (argc < 1) return ps_error(PS_EUSAGE, "gen needs a scene name");
  if (rank_of() != 0) return PS_OK;
  return scene_generate(argv[0], argc - 1, argv + 1, stdout);
}

/* `parasol partition DECK --parts LIST --strategy NAME|all [--csv] [--weights FILE]` */
static int cmd_partition(int argc, char **argv)
{
  const char *deck = NULL, *strategies = "all", *weights = NULL, *plist = NULL;
  int csv = 0;
  for (int i = 0; i < argc; i++) {
    const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    int valued = !strcmp(o, "--parts") || !strcmp(o, "--strategy") || !strcmp(o, "--weights");
    if (valued && !v) return ps_error(PS_EUSAGE, "partition: option %s needs a value", o);
    if (!strcmp(o, "--parts")) { plist = v; i++; }
    else if (!strcmp(o, "--strategy")) { strategies = v; i++; }
    else if (!strcmp(o, "--weights")) { weights = v; i++; }
    else if (!strcmp(o, "--csv")) csv = 1;
    else if (o[0] == '-') return ps_error(PS_EUSAGE, "partition: unknown option '%s'", o);
    else if (!deck) deck = o;
    else return ps_error(PS_EUSAGE, "partition: more than one deck given ('%s' and '%s')", deck, o);
  }
  if (!deck) return ps_error(PS_EUSAGE, "partition needs a deck file");
  if (!plist) return ps_error(PS_EUSAGE, "partition needs --parts LIST (e.g. 2,4,8)");
  /* as many entries as the list has (a list is at most one entry per two characters) */
  size_t cap = strlen(plist) / 2 + 1;
  int *parts = ps_malloc(cap * sizeof *parts), np = 0;
  for (const char *p = plist; *p;) {
    char *end;
    long x = strtol(p, &end, 10);
    if (end == p || x < 1 || x > 1000000 || (*end && *end != ',') || (size_t)np == cap) {
      free(parts);
      return ps_error(PS_EUSAGE, "partition: --parts wants a comma-separated list of integers in 1..1000000, got '%.200s%s'",
                      plist, strlen(plist) > 200 ? "..." : "");
    }
    parts[np++] = (int)x;
    p = *end ? end + 1 : end;
  }
  if (np == 0) { free(parts); return ps_error(PS_EUSAGE, "partition: --parts is empty; give e.g. 2,4,8"); }
  if (rank_of() != 0) { free(parts); return PS_OK; }
  model m;
  int rs = deck_read(deck, &m);
  if (rs) { free(parts); return rs; }
  balance_weights w;
  balance_weights_default(&w);
  int st = weights ? balance_weights_read(weights, &w) : PS_OK;
  if (!st) st = balance_report(&m, parts, np, strategies, csv, &w, stdout);
  model_destroy(&m);
  free(parts);
  return st;
}

/* `parasol calibrate [--out FILE] [--seconds S]` */
static int cmd_calibrate(int argc, char **argv)
{
  const char *out = NULL;
  double seconds = 2.0;
  for (int i = 0; i < argc; i++) {
    const char *o = argv[i];
    if ((!strcmp(o, "--out") || !strcmp(o, "--seconds")) && i + 1 >= argc)
      return ps_error(PS_EUSAGE, "calibrate: option %s needs a value", o);
    if (!strcmp(o, "--out")) out = argv[++i];
    else if (!strcmp(o, "--seconds")) {
      char *end;
      seconds = strtod(argv[++i], &end);
      if (end == argv[i] || *end || !(seconds > 0 && seconds < 3600))
        return ps_error(PS_EUSAGE, "calibrate: --seconds wants a number in (0, 3600), got '%.40s'", argv[i]);
    } else if (o[0] == '-') return ps_error(PS_EUSAGE, "calibrate: unknown option '%s'", o);
    else return ps_error(PS_EUSAGE, "calibrate takes no operand, got '%s'", o);
  }
  if (rank_of() != 0) return PS_OK;
  balance_weights w;
  CALL(calibrate_weights(&w, seconds));
  CALL(balance_weights_write(out, &w));
  const char *xdg = getenv("XDG_CACHE_HOME");
  printf("calibrated element costs (ns of element-phase CPU per element and Newton iteration), written to %s%s\n",
         out ? out : (xdg && *xdg ? xdg : "~/.cache"), out ? "" : "/parasol/weights");
  for (int t = 0; t < ELEM_NTYPES; t++) printf("  %-6s %10.1f\n", kernel_name(t), w.cost[t]);
  for (int t = 0; t < ELEM_NMEMB; t++) printf("  %-6s %10.1f (wrinkling)\n", kernel_name(t), w.cost_wrinkle[t]);
  return PS_OK;
}

/* `parasol --version`: what a bug report needs to rebuild this binary. */
static void print_version(FILE *f)
{
  fprintf(f, "parasol %s\n", PARASOL_VERSION);
  fprintf(f, "  commit:   %s\n", PARASOL_COMMIT);
#if defined(__clang__)
  fprintf(f, "  compiler: clang %s (CC=%s)\n", __clang_version__, PARASOL_CC);
#elif defined(__GNUC__)
  fprintf(f, "  compiler: gcc %s (CC=%s)\n", __VERSION__, PARASOL_CC);
#else
  fprintf(f, "  compiler: unknown\n");
#endif
  fprintf(f, "  flags:    %s\n", PARASOL_CFLAGS);
#ifdef _OPENMP
  fprintf(f, "  OpenMP:   %d\n", _OPENMP);
#endif
  char lib[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0, major = 0, minor = 0;
  MPI_Get_library_version(lib, &len);
  lib[strcspn(lib, "\n")] = '\0';   /* Open MPI's first line names it and its version */
  while (len > 0 && (lib[len - 1] == ',' || lib[len - 1] == ' ')) lib[--len] = '\0';
  MPI_Get_version(&major, &minor);
  fprintf(f, "  MPI:      %s (MPI %d.%d)\n", lib, major, minor);
  fprintf(f, "  METIS:    %d.%d.%d (idx_t %d bits, real_t %d bits)\n", METIS_VER_MAJOR, METIS_VER_MINOR,
          METIS_VER_SUBMINOR, IDXTYPEWIDTH, REALTYPEWIDTH);
  unsigned hv = hwloc_get_api_version();
  fprintf(f, "  hwloc:    API %u.%u.%u (built against %u.%u.%u)\n", hv >> 16, (hv >> 8) & 0xff, hv & 0xff,
          (unsigned)HWLOC_API_VERSION >> 16, ((unsigned)HWLOC_API_VERSION >> 8) & 0xff,
          (unsigned)HWLOC_API_VERSION & 0xff);
#ifdef PARASOL_SMPI
  fprintf(f, "  hypre:    none (SimGrid SMPI build: simulated clock, one thread per rank)\n");
#else
  HYPRE_Int hmaj = 0, hmin = 0, hpat = 0;
  HYPRE_VersionNumber(&hmaj, &hmin, &hpat, NULL);
  fprintf(f, "  hypre:    %d.%d.%d (built against %s)\n", (int)hmaj, (int)hmin, (int)hpat, HYPRE_RELEASE_VERSION);
#endif
}

/* The options of each command that take no value: "--quiet=1" is a usage error. */
static int is_flag(const char *cmd, const char *opt, size_t len)
{
  static const char *const flags[][4] = {{"run", "--bind", "--quiet", "--progress"}, {"partition", "--csv", NULL, NULL}};
  for (size_t c = 0; c < sizeof flags / sizeof flags[0]; c++) {
    if (strcmp(cmd, flags[c][0]) != 0) continue;
    for (int k = 1; k < 4 && flags[c][k]; k++)
      if (strlen(flags[c][k]) == len && strncmp(flags[c][k], opt, len) == 0) return 1;
  }
  return 0;
}

/* "--opt=value" becomes "--opt" "value" (split at the first '='), for every command;
 * *out is argv's copy with room for the split (free it). */
static int split_equals(const char *cmd, int argc, char **argv, char ***out, int *outc, char **store)
{
  size_t bytes = 0;
  for (int i = 0; i < argc; i++) bytes += strlen(argv[i]) + 1;
  char **v = ps_malloc((size_t)(2 * argc + 1) * sizeof *v), *buf = ps_malloc(bytes + 1), *w = buf;
  int n = 0;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i], *eq = strncmp(a, "--", 2) == 0 ? strchr(a, '=') : NULL;
    if (!eq || eq == a + 2) { v[n++] = argv[i]; continue; }
    size_t k = (size_t)(eq - a);
    if (is_flag(cmd, a, k)) {
      free(v); free(buf);
      return ps_error(PS_EUSAGE, "%s: option %.*s takes no value, got '%s'", cmd, (int)k, a, a);
    }
    memcpy(w, a, k); w[k] = '\0';
    v[n++] = w; w += k + 1;
    v[n++] = (char *)eq + 1;
  }
  v[n] = NULL;
  *out = v; *outc = n; *store = buf;
  return PS_OK;
}

static int asks_help(int argc, char **argv)
{
  for (int i = 0; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) return 1;
  return 0;
}

/* Each line of a (possibly multi-line) message as "parasol: LINE". */
static void print_error(const char *msg)
{
  while (*msg) {
    size_t n = strcspn(msg, "\n");
    fprintf(stderr, "parasol: %.*s\n", (int)n, msg);
    msg += n + (msg[n] == '\n');
  }
}

int main(int argc, char **argv)
{
  int st = env_read();   /* the PARASOL_* switches, before anything reads one */
  int provided;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  amg_library_init();
  int rank = rank_of();
  const char *cmd = argc >= 2 ? argv[1] : "";
  const char *usage = usage_main;
  int scenes = 1;
  if (!strcmp(cmd, "run")) { usage = usage_run; scenes = 0; }
  else if (!strcmp(cmd, "gen")) { usage = usage_gen; scenes = 1; }
  else if (!strcmp(cmd, "partition")) { usage = usage_partition; scenes = 0; }
  else if (!strcmp(cmd, "calibrate")) { usage = usage_calibrate; scenes = 0; }
  char **av = NULL, *store = NULL;
  int ac = 0;
  if (st) {
    /* a PARASOL_TEST_HOOKS that does not parse: reported below */
  } else if (argc < 2) {
    st = ps_error(PS_EUSAGE, "no command given");
  } else if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
    if (rank == 0) print_usage(stdout, usage_main, 1);
  } else if (!strcmp(cmd, "--version")) {
    if (rank == 0) print_version(stdout);
  } else if (usage == usage_main) {
    st = ps_error(PS_EUSAGE, "unknown command '%s' (run, gen, partition, calibrate)", cmd);
  } else if ((st = split_equals(cmd, argc - 2, argv + 2, &av, &ac, &store)) != PS_OK) {
    /* reported below */
  } else if (!strcmp(cmd, "gen") && ac >= 2 && asks_help(ac - 1, av + 1)) {
    if (rank == 0) st = scene_usage(av[0], stdout);
  } else if (asks_help(ac, av)) {
    if (rank == 0) print_usage(stdout, usage, scenes);
  } else if (!strcmp(cmd, "run")) {
    st = run_command(ac, av);
  } else if (!strcmp(cmd, "partition")) {
    st = cmd_partition(ac, av);
  } else if (!strcmp(cmd, "calibrate")) {
    st = cmd_calibrate(ac, av);
  } else {
    st = cmd_gen(ac, av);
  }
  if (st && rank == 0) {
    print_error(ps_errmsg());
    if (st == PS_EUSAGE) {
      fputc('\n', stderr);
      /* gen: the keys of the scene named, when it is one, not every scene's */
      if (usage == usage_gen && ac >= 1 && scene_usage(av[0], stderr) == PS_OK) fputs(exit_codes, stderr);
      else print_usage(stderr, usage, scenes);
    }
  }
  int code = st == PS_OK ? 0 : st == PS_ENUMERIC ? 2 : st == PS_EUSAGE ? PS_EXIT_USAGE : 1;
  free(av);
  free(store);
  fflush(stdout);
  amg_library_finalize();
  MPI_Finalize();
  return code;
}

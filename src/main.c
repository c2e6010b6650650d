/* main.c: the command line — parasol run | gen | partition | calibrate (DESIGN §9).
 * Exit codes: 0 success, 1 bad input (deck, option, unwritable output), 2 numerical
 * failure (with the step and the reason). */
#include "amg.h"
#include "deck.h"
#include "error.h"
#include "model.h"
#include "run.h"
#include "types.h"
#include "scenes/scenes.h"
#include "../balance/balance.h"

#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *usage =
  "usage:\n"
  "  parasol run DECK [--out DIR] [--balance STRATEGY] [--threads N] [--bind] [--timing-json F]\n"
  "                   [--precond jacobi|bjacobi|twolevel|amg] [--checkpoint-every N] [--restart FILE]\n"
  "                   [--weights FILE] [--forcing ew|fixed] [--product ebe|assembled] [--tangent kept|fresh]\n"
  "                   [--mass lumped|consistent]\n"
  "                   [--quiet]\n"
  "  parasol gen airbag|airbag-classic|g12|hencky|catenary [--key value ...] > deck.inp\n"
  "  parasol partition DECK --parts LIST --strategy NAME|all [--csv] [--weights FILE]\n"
  "  parasol calibrate [--out weights.txt] [--seconds S]\n"
  "  parasol --help | --version\n"
  "Under MPI: mpirun -np P build/parasol run DECK ...\n";

static int rank_of(void) { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }

static int cmd_gen(int argc, char **argv)
{
  if (argc < 1) return ps_error(PS_EINPUT, "gen needs a scene name (see parasol --help)");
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
    if (!strcmp(o, "--parts") && v) { plist = v; i++; }
    else if (!strcmp(o, "--strategy") && v) { strategies = v; i++; }
    else if (!strcmp(o, "--weights") && v) { weights = v; i++; }
    else if (!strcmp(o, "--csv")) csv = 1;
    else if (o[0] == '-') return ps_error(PS_EINPUT, "partition: unknown option or missing value '%s'", o);
    else if (!deck) deck = o;
    else return ps_error(PS_EINPUT, "partition: more than one deck given");
  }
  if (!deck) return ps_error(PS_EINPUT, "partition needs a deck file");
  if (!plist) return ps_error(PS_EINPUT, "partition needs --parts LIST (e.g. 2,4,8)");
  /* as many entries as the list has (a list is at most one entry per two characters) */
  size_t cap = strlen(plist) / 2 + 1;
  int *parts = ps_malloc(cap * sizeof *parts), np = 0;
  for (const char *p = plist; *p;) {
    char *end;
    long x = strtol(p, &end, 10);
    if (end == p || x < 1 || x > 1000000 || (*end && *end != ',') || (size_t)np == cap) {
      free(parts);
      return ps_error(PS_EINPUT, "partition: --parts wants a comma-separated list of integers in 1..1000000, got '%.200s%s'",
                      plist, strlen(plist) > 200 ? "..." : "");
    }
    parts[np++] = (int)x;
    p = *end ? end + 1 : end;
  }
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
    if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!strcmp(argv[i], "--seconds") && i + 1 < argc) {
      char *end;
      seconds = strtod(argv[++i], &end);
      if (*end || !(seconds > 0 && seconds < 3600)) return ps_error(PS_EINPUT, "calibrate: --seconds wants a number in (0, 3600)");
    } else return ps_error(PS_EINPUT, "calibrate: unknown option or missing value '%s'", argv[i]);
  }
  if (rank_of() != 0) return PS_OK;
  balance_weights w;
  CALL(balance_calibrate(&w, seconds));
  CALL(balance_weights_write(out, &w));
  const char *xdg = getenv("XDG_CACHE_HOME");
  printf("calibrated element costs (ns of element-phase CPU per element and Newton iteration), written to %s%s\n",
         out ? out : (xdg && *xdg ? xdg : "~/.cache"), out ? "" : "/parasol/weights");
  for (int t = 0; t < ELEM_NTYPES; t++) printf("  %-6s %10.1f\n", kernel_name(t), w.cost[t]);
  for (int t = 0; t < 3; t++) printf("  %-6s %10.1f (wrinkling)\n", kernel_name(t), w.cost_wrinkle[t]);
  return PS_OK;
}

int main(int argc, char **argv)
{
  int provided;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  amg_library_init();
  int rank = rank_of();
  int st = PS_OK;
  if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    if (rank == 0) { fputs(usage, argc < 2 ? stderr : stdout); if (argc >= 2) scene_list(stdout); }
    st = argc < 2 ? PS_EINPUT : PS_OK;
  } else if (!strcmp(argv[1], "--version")) {
    if (rank == 0) printf("parasol %s\n", PARASOL_VERSION);
  } else if (!strcmp(argv[1], "run")) {
    st = run_command(argc - 2, argv + 2);
  } else if (!strcmp(argv[1], "partition")) {
    st = cmd_partition(argc - 2, argv + 2);
  } else if (!strcmp(argv[1], "calibrate")) {
    st = cmd_calibrate(argc - 2, argv + 2);
  } else if (!strcmp(argv[1], "gen")) {
    st = cmd_gen(argc - 2, argv + 2);
  } else {
    st = ps_error(PS_EINPUT, "unknown command '%s' (run, gen, partition, calibrate; see --help)", argv[1]);
  }
  if (st && rank == 0) fprintf(stderr, "parasol: %s\n", ps_errmsg());
  int code = st == PS_OK ? 0 : st == PS_ENUMERIC ? 2 : 1;
  fflush(stdout);
  amg_library_finalize();
  MPI_Finalize();
  return code;
}

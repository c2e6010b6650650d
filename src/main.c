/* main.c: the command line — parasol run | gen | partition | calibrate (DESIGN §9).
 * Exit codes: 0 success, 1 bad input (deck, option, unwritable output), 2 numerical
 * failure (with the step and the reason). */
#include "error.h"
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
  "                   [--precond jacobi|amg] [--checkpoint-every N] [--restart FILE]\n"
  "                   [--weights FILE] [--quiet]\n"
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

int main(int argc, char **argv)
{
  int provided;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = rank_of();
  int st = PS_OK;
  if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    if (rank == 0) { fputs(usage, argc < 2 ? stderr : stdout); if (argc >= 2) scene_list(stdout); }
    st = argc < 2 ? PS_EINPUT : PS_OK;
  } else if (!strcmp(argv[1], "--version")) {
    if (rank == 0) printf("parasol %s\n", PARASOL_VERSION);
  } else if (!strcmp(argv[1], "run")) {
    st = run_command(argc - 2, argv + 2);
  } else if (!strcmp(argv[1], "gen")) {
    st = cmd_gen(argc - 2, argv + 2);
  } else {
    st = ps_error(PS_EINPUT, "unknown command '%s' (run, gen, partition, calibrate; see --help)", argv[1]);
  }
  if (st && rank == 0) fprintf(stderr, "parasol: %s\n", ps_errmsg());
  int code = st == PS_OK ? 0 : st == PS_ENUMERIC ? 2 : 1;
  fflush(stdout);
  MPI_Finalize();
  return code;
}

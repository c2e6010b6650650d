/* smpi-msgcost.c: the host time SimGrid's SMPI spends per simulated operation, apart from
 * parasol (experiments/speedup/results/smpi-hostcost-2026-12-21.txt, item 5). Every rank
 * posts N operations of K doubles:
 *   mode 0: N MPI_Allreduce (sum);
 *   mode 1: N halo-like exchanges with the NK ranks on either side of it in a ring (2 NK
 *           receives, 2 NK sends, one MPI_Waitall), the pattern of parasol's products.
 * `make` builds it with mpicc like every benchmark source under experiments/ (a plain MPI
 * program in build/experiments/speedup/); for SMPI build and run it with SimGrid's tools
 * (the host time is what `date` measures around smpirun):
 *   smpicc -O2 -o /tmp/msgcost experiments/speedup/smpi-msgcost.c
 *   smpirun -np 128 -platform experiments/speedup/platforms/cluster128.xml -hostfile HOSTS \
 *     /tmp/msgcost N K MODE [NK] */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

#define KMAX 64
#define NKMAX 8

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int r, p;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  MPI_Comm_size(MPI_COMM_WORLD, &p);
  if (argc < 4) {
    if (r == 0) fprintf(stderr, "usage: smpi-msgcost N K MODE [NK]\n");
    MPI_Finalize();
    return 64;
  }
  const int n = atoi(argv[1]), k = atoi(argv[2]), mode = atoi(argv[3]), nk = argc > 4 ? atoi(argv[4]) : 3;
  if (n < 0 || k < 1 || k > KMAX || nk < 1 || nk > NKMAX || (mode == 1 && 2 * nk >= p)) {
    if (r == 0) fprintf(stderr, "smpi-msgcost: N >= 0, 1 <= K <= %d, 1 <= NK <= %d, 2 NK < ranks (mode 1)\n", KMAX, NKMAX);
    MPI_Finalize();
    return 64;
  }
  static double x[KMAX], in[2 * NKMAX][KMAX], out[2 * NKMAX][KMAX];
  MPI_Request rq[4 * NKMAX];
  const double t0 = MPI_Wtime();
  for (int i = 0; i < n; i++) {
    if (mode == 0) {
      MPI_Allreduce(MPI_IN_PLACE, x, k, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
      continue;
    }
    int m = 0;
    for (int j = 1; j <= nk; j++) {
      MPI_Irecv(in[2 * j - 2], k, MPI_DOUBLE, (r + j) % p, 1, MPI_COMM_WORLD, &rq[m++]);
      MPI_Irecv(in[2 * j - 1], k, MPI_DOUBLE, (r - j + p) % p, 1, MPI_COMM_WORLD, &rq[m++]);
    }
    for (int j = 1; j <= nk; j++) {
      MPI_Isend(out[2 * j - 2], k, MPI_DOUBLE, (r + j) % p, 1, MPI_COMM_WORLD, &rq[m++]);
      MPI_Isend(out[2 * j - 1], k, MPI_DOUBLE, (r - j + p) % p, 1, MPI_COMM_WORLD, &rq[m++]);
    }
    MPI_Waitall(m, rq, MPI_STATUSES_IGNORE);
  }
  if (r == 0) printf("mode %d, %d operations, %d ranks: %.6f s simulated\n", mode, n, p, MPI_Wtime() - t0);
  MPI_Finalize();
  return 0;
}

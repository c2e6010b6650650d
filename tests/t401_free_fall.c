/* t401_free_fall: a payload (MASS element) falling under gravity through the whole run
 * path: HHT-alpha integrates constant acceleration exactly, so u3(t) = -g t^2/2 to
 * round-off, for alpha = 0 and -0.3, from rest and with an initial velocity. */
#include "lib/run_util.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const char *dir = ru_tmpdir("t401");
  const double alphas[2] = {0.0, -0.3};
  for (int ia = 0; ia < 2; ia++) {
    char deck[2048], path[512], out[512], hist[600];
    snprintf(deck, sizeof deck,
             "*HEADING\nfree fall\n*NODE\n7, 1.0, 2.0, 3.0\n*ELEMENT, TYPE=MASS, ELSET=P\n1, 7\n"
             "*MASS, ELSET=P\n2.5\n*NSET, NSET=N\n7\n"
             "*INITIAL CONDITIONS, TYPE=VELOCITY\nN, 1, 0.5\n"
             "*STEP\n*DYNAMIC, ALPHA=%g, DIRECT\n0.01, 1.0\n*DLOAD\nP, GRAV, 9.81, 0, 0, -1\n"
             "*NODE PRINT, NSET=N, FREQUENCY=1\nU\n*END STEP\n", alphas[ia]);
    snprintf(path, sizeof path, "%s/fall%d.inp", dir, ia);
    snprintf(out, sizeof out, "%s/out%d", dir, ia);
    ru_write(path, deck);
    if (ru_run(path, "--out", out, "--quiet", NULL) != 0) FAIL("run failed: %s", ps_errmsg());
    snprintf(hist, sizeof hist, "%s/history-N.csv", out);
    ru_hist h = ru_read_history(hist);
    if (h.n != 100) FAIL("expected 100 rows, got %d", h.n);
    for (int i = 0; i < h.n; i++) {
      double t = h.t[i], uz = -0.5 * 9.81 * t * t, ux = 0.5 * t;
      if (h.node[i] != 7) FAIL("row %d: node %lld", i, h.node[i]);
      if (fabs(h.u[3 * i + 2] - uz) > 1e-12 * fabs(uz) + 1e-15 || fabs(h.u[3 * i] - ux) > 1e-12 * ux + 1e-15 ||
          h.u[3 * i + 1] != 0.0)
        FAIL("alpha=%g t=%g: u=(%.17g, %.17g, %.17g), exact (%.17g, 0, %.17g)", alphas[ia], t, h.u[3 * i],
             h.u[3 * i + 1], h.u[3 * i + 2], ux, uz);
    }
    if (fabs(h.t[h.n - 1] - 1.0) > 1e-12) FAIL("last time %.17g", h.t[h.n - 1]);
    ru_free(&h);
  }
  MPI_Finalize();
  return 0;
}

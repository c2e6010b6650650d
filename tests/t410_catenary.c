/* t410_catenary: the hanging chain of `parasol gen catenary` (supports 10 m apart, 12 m, EA = 1e5 N,
 * 10 N/m, 20 T3D2), settled by damping through the whole run path: the horizontal tension
 * H = N dx/l with the SVK force N = EA Eg l/L, Eg = (l^2 - L^2)/(2 L^2), taken from the last printed
 * state on the first and on the last element, agrees between the two ends (1e-8), equals the exact
 * discrete SVK answer 46.8188343 N within 1e-6 relative, and Irvine's elastic catenary 46.852985 N
 * within 0.1 %. */
#include "lib/run_util.h"
#include "deck.h"
#include "scenes/scenes.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const char *dir = ru_tmpdir("t410");
  char path[512], out[512], hist[600];
  snprintf(path, sizeof path, "%s/catenary.inp", dir);
  snprintf(out, sizeof out, "%s/out", dir);
  ru_gen_scene("catenary", path);
  /* the 1e-8 agreement of the two ends asks for equilibrium well inside the default NEWTON TOL
   * of 1e-6 (with the Eisenstat-Walker default an increment ends just inside it): the deck says
   * so, as a verification deck should */
  if (ru_rank() == 0) {
    FILE *f = fopen(path, "r");
    static char text[1 << 20];
    size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
    if (f) fclose(f);
    text[n] = 0;
    char *st = strstr(text, "*STEP");
    if (!st) FAIL("no *STEP in the catenary deck");
    f = fopen(path, "w");
    if (!f) FAIL("cannot rewrite %s", path);
    fwrite(text, 1, (size_t)(st - text), f);
    fputs("*SOLVER, NEWTON TOL=1e-9\n", f);
    fputs(st, f);
    fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);

  model m;
  if (deck_read(path, &m) != 0) FAIL("deck_read: %s", ps_errmsg());
  if (m.nelem != 20 || m.nsec != 1 || m.nmat != 1) FAIL("unexpected model: %lld elements", (long long)m.nelem);
  const double EA = m.mats[0].E * m.secs[0].value;
  if (fabs(EA - 1e5) > 1e-6) FAIL("EA = %.17g, want 1e5", EA);

  if (ru_run(path, "--out", out, "--quiet", "--threads", "1", NULL) != 0) FAIL("run failed: %s", ps_errmsg());
  snprintf(hist, sizeof hist, "%s/history-CHAIN.csv", out);
  ru_hist h = ru_read_history(hist);
  if (h.n < (int)m.nnode) FAIL("history has %d rows", h.n);
  const double tend = h.t[h.n - 1];
  if (fabs(tend - 20.0) > 1e-9) FAIL("last printed time %.17g, want 20", tend);

  /* current positions at the last printed time */
  double *x = malloc(3 * (size_t)m.nnode * sizeof *x);
  char *seen = calloc((size_t)m.nnode, 1);
  for (int r = 0; r < h.n; r++) {
    if (h.t[r] != tend) continue;
    gidx i = model_node_index(&m, (gidx)h.node[r]);
    if (i < 0) FAIL("history node %lld not in the deck", h.node[r]);
    for (int k = 0; k < 3; k++) {
      if (!isfinite(h.u[3 * r + k])) FAIL("node %lld: non-finite displacement", h.node[r]);
      x[3 * i + k] = m.X[3 * i + k] + h.u[3 * r + k];
    }
    seen[i] = 1;
  }
  for (gidx i = 0; i < m.nnode; i++)
    if (!seen[i]) FAIL("node %lld missing from the last printed state", (long long)m.node_id[i]);

  double H[2];
  gidx ends[2] = {0, m.nelem - 1};
  for (int k = 0; k < 2; k++) {
    gidx e = ends[k], a = m.eind[m.eptr[e]], b = m.eind[m.eptr[e] + 1];
    double L2 = 0, l2 = 0;
    for (int c = 0; c < 3; c++) {
      double dX = m.X[3 * b + c] - m.X[3 * a + c], dx = x[3 * b + c] - x[3 * a + c];
      L2 += dX * dX;
      l2 += dx * dx;
    }
    double L = sqrt(L2), l = sqrt(l2), Eg = (l2 - L2) / (2 * L2), N = EA * Eg * l / L;
    if (!(N > 0)) FAIL("element %lld is not in tension (N = %g)", (long long)m.elem_id[e], N);
    H[k] = N * fabs(x[3 * b] - x[3 * a]) / l;
  }
  const double svk = 46.8188343, irvine = 46.852985;
  /* 1e-8: the settled chain still moves by Newton's noise, |u1 - u0| ~ 2e-12 m per increment,
   * and HHT's alpha-blend of the internal forces then leaves a horizontal imbalance of about
   * |alpha| EA/l |u1 - u0| ~ 0.1 x 1.7e5 N/m x 3e-12 m = 5e-8 N = 1e-9 H, which the round-off
   * of the operator product moves (1.1e-10 element by element, 1.2e-9 assembled); EW's
   * looser increments give 3e-5 */
  if (fabs(H[0] - H[1]) > 1e-8 * H[0]) FAIL("H first element %.12g != last element %.12g", H[0], H[1]);
  for (int k = 0; k < 2; k++) {
    if (fabs(H[k] - svk) > 1e-6 * svk) FAIL("H = %.12g (end %d), want SVK discrete %.9g within 1e-6", H[k], k, svk);
    if (fabs(H[k] - irvine) > 1e-3 * irvine) FAIL("H = %.12g, more than 0.1%% from Irvine's %.9g", H[k], irvine);
  }
  free(x);
  free(seen);
  ru_free(&h);
  model_destroy(&m);
  MPI_Finalize();
  return 0;
}

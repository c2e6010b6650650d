/* t414_hencky_quadratic: the clamped disc of `parasol gen hencky --n 8` meshed with M3D6 (384
 * six-node triangles) and with M3D8 (192 eight-node quadrilaterals) solved by the
 * *STATIC step: the centre deflection at the step's end is within 0.5 % of Hencky's
 * w0 = 0.65344 a (p a/(E t))^(1/3) (t411's tolerance for M3D4), pointing -z, the centre not
 * moving in plane. Both run with the defaults: on M3D6 block Jacobi leaves GMRES at its
 * 2000-iteration cap in this flat, prestress-only start and the step falls back to AMG
 * (docs/SOLVER.md; without the fallback it failed after 10 cut-backs). */
#include "lib/run_util.h"
#include "deck.h"
#include "scenes/scenes.h"
#include "kernel.h"

static void check_type(const char *dir, const char *type)
{
  char path[512], out[512], hist[600];
  snprintf(path, sizeof path, "%s/hencky-%s.inp", dir, type);
  snprintf(out, sizeof out, "%s/out-%s", dir, type);
  char *args[] = {"--type", (char *)type, "--n", "8"};
  FILE *f = fopen(path, "w");
  if (!f || scene_generate("hencky", 4, args, f) != 0 || fclose(f) != 0) FAIL("gen hencky --type %s: %s", type, ps_errmsg());
  model m;
  if (deck_read(path, &m) != 0) FAIL("deck_read: %s", ps_errmsg());
  const int want = strcmp(type, "M3D6") == 0 ? ELEM_M3D6 : ELEM_M3D8;
  for (gidx e = 0; e < m.nelem; e++)
    if (m.etype[e] != want) FAIL("%s deck: element %lld is %s", type, (long long)e, kernel_name(m.etype[e]));
  double w0;
  long long cid;
  ru_hencky_w0(&m, &w0, &cid);
  if (ru_run(path, "--out", out, "--quiet", "--threads", "1", NULL) != 0) FAIL("%s run failed: %s", type, ps_errmsg());
  snprintf(hist, sizeof hist, "%s/history-CENTER.csv", out);
  ru_hist h = ru_read_history(hist);
  if (h.n < 1) FAIL("%s: empty history", type);
  const int r = h.n - 1;
  if (h.node[r] != cid) FAIL("%s: history node %lld, want %lld", type, h.node[r], cid);
  if (fabs(h.t[r] - m.steps[0].total) > 1e-9) FAIL("%s: last time %.17g, want the step end %g", type, h.t[r], m.steps[0].total);
  const double w = -h.u[3 * r + 2];
  if (!(fabs(w - w0) <= 5e-3 * w0))
    FAIL("%s: centre deflection %.9g m, Hencky %.9g m: %.3f %% off (allowed 0.5 %%)", type, w, w0, 100 * (w - w0) / w0);
  if (fabs(h.u[3 * r]) > 1e-6 * w0 || fabs(h.u[3 * r + 1]) > 1e-6 * w0)
    FAIL("%s: centre moved in plane: u1 = %g, u2 = %g", type, h.u[3 * r], h.u[3 * r + 1]);
  if (getenv("T414_VERBOSE")) printf("%s: w %.9g, w0 %.9g, %.4f %%\n", type, w, w0, 100 * (w - w0) / w0);
  ru_free(&h);
  model_destroy(&m);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const char *dir = ru_tmpdir("t414");
  check_type(dir, "M3D6");
  check_type(dir, "M3D8");
  MPI_Finalize();
  return 0;
}

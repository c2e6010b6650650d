/* t411_hencky: the clamped disc of `parasol gen hencky` (default mesh: 768 M3D4, nu = 0.3,
 * p a/(E t) = 1e-4) solved by the *STATIC step: the centre deflection at the end of the step is
 * within 0.5 % of Hencky's w0 = 0.65344 a (p a/(E t))^(1/3), pointing -z (normals +z, positive
 * pressure against them). a, p, E, t, nu are read back from the generated deck. */
#include "lib/run_util.h"
#include "deck.h"
#include "scenes/scenes.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const char *dir = ru_tmpdir("t411");
  char path[512], out[512], hist[600];
  snprintf(path, sizeof path, "%s/hencky.inp", dir);
  snprintf(out, sizeof out, "%s/out", dir);
  ru_gen_scene("hencky", path);

  model m;
  if (deck_read(path, &m) != 0) FAIL("deck_read: %s", ps_errmsg());
  if (m.nmat != 1 || m.nsec != 1 || m.nstep != 1 || m.steps[0].kind != STEP_STATIC) FAIL("unexpected deck layout");
  if (m.steps[0].ndload != 1 || m.steps[0].dloads[0].kind != DLOAD_P) FAIL("expected one pressure load");
  const double nu = m.mats[0].nu;
  if (fabs(nu - 0.3) > 1e-12) FAIL("nu = %g: the 0.65344 coefficient is for nu = 0.3", nu);
  double w0;
  long long cid;
  const double q = ru_hencky_w0(&m, &w0, &cid);
  if (!(q > 0 && q < 1e-3)) FAIL("p a/(E t) = %g is not small", q);

  if (ru_run(path, "--out", out, "--quiet", "--threads", "1", NULL) != 0) FAIL("run failed: %s", ps_errmsg());
  snprintf(hist, sizeof hist, "%s/history-CENTER.csv", out);
  ru_hist h = ru_read_history(hist);
  if (h.n < 1) FAIL("empty history");
  const int r = h.n - 1;
  if (h.node[r] != cid) FAIL("history node %lld, want %lld", h.node[r], cid);
  if (fabs(h.t[r] - m.steps[0].total) > 1e-9) FAIL("last time %.17g, want the step end %g", h.t[r], m.steps[0].total);
  const double w = -h.u[3 * r + 2];
  if (!(fabs(w - w0) <= 5e-3 * w0))
    FAIL("centre deflection %.9g m (u3 = %.9g), Hencky %.9g m: %.3f %% off (allowed 0.5 %%)", w, h.u[3 * r + 2], w0,
         100 * (w - w0) / w0);
  if (fabs(h.u[3 * r]) > 1e-6 * w0 || fabs(h.u[3 * r + 1]) > 1e-6 * w0)
    FAIL("centre moved in plane: u1 = %g, u2 = %g", h.u[3 * r], h.u[3 * r + 1]);
  ru_free(&h);
  model_destroy(&m);
  MPI_Finalize();
  return 0;
}

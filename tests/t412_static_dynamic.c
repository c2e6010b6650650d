/* t412_static_dynamic: the same settled problem by *STATIC and by damped *DYNAMIC agrees.
 * A pinned two-cable 'V' (nodes (0,0,0), (1,0,-0.5), (2,0,0); EA = 1e4 N, SVK) carries 100 N
 * down at the kink (a 1 % stretch: geometrically nonlinear). Both runs set
 * NEWTON TOL=1e-10, GMRES TOL=1e-12.
 *   - static (10 increments): kink deflection = the exact SVK equilibrium 2 N (0.5 + w)/l = F,
 *     N = EA lam (lam^2 - 1)/2, to 1e-8 relative (the Newton tolerance times the 2x2 stiffness
 *     condition number ~4, with margin);
 *   - dynamic (HHT alpha = -0.1, dt = 1e-3 s, 0.3 s, C = 400 M: the kink mode, omega ~ 180-220
 *     rad/s, decays at >= 117 1/s, so the transient left at 0.3 s is < e^-35 of the 2.6 cm
 *     deflection): the settled kink position equals the static one to 1e-8 relative;
 *   - by symmetry the kink does not move sideways (|u1| < 1e-12 m) in either run. */
#include "lib/run_util.h"

static const char *deck_fmt =
  "*HEADING\nV cable, point load at the kink\n"
  "*NODE, NSET=ALL\n1, 0, 0, 0\n2, 1, 0, -0.5\n3, 2, 0, 0\n"
  "*ELEMENT, TYPE=T3D2, ELSET=V\n1, 1, 2\n2, 2, 3\n"
  "*NSET, NSET=KINK\n2\n*NSET, NSET=ENDS\n1, 3\n"
  "*MATERIAL, NAME=ROPE\n*ELASTIC\n1e8, 0.3\n*DENSITY\n1000\n*DAMPING, ALPHA=400\n"
  "*SOLID SECTION, ELSET=V, MATERIAL=ROPE\n1e-4\n"
  "*BOUNDARY\nENDS, 1, 3\nKINK, 2, 2\n"
  "*STEP, NLGEOM\n*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12\n%s\n%s\n"
  "*CLOAD\nKINK, 3, -100\n*NODE PRINT, NSET=KINK, FREQUENCY=%d\nU\n*END STEP\n";

/* kink deflection w > 0 (downwards) of the exact SVK equilibrium */
static double exact_w(double EA, double F)
{
  const double L0 = sqrt(1.25);
  double lo = 0, hi = 0.5;
  for (int it = 0; it < 200; it++) {
    double w = 0.5 * (lo + hi), h = 0.5 + w, l = sqrt(1 + h * h), lam = l / L0;
    double N = EA * lam * (lam * lam - 1) / 2;
    if (2 * N * h / l < F) lo = w; else hi = w;
  }
  return 0.5 * (lo + hi);
}

static void run_one(const char *dir, const char *tag, const char *proc, const char *data, int freq, double tend,
                    double *u1, double *u3)
{
  char deck[4096], path[512], out[512], hist[600];
  snprintf(deck, sizeof deck, deck_fmt, proc, data, freq);
  snprintf(path, sizeof path, "%s/%s.inp", dir, tag);
  snprintf(out, sizeof out, "%s/out-%s", dir, tag);
  ru_write(path, deck);
  if (ru_run(path, "--out", out, "--quiet", "--threads", "1", NULL) != 0) FAIL("%s run failed: %s", tag, ps_errmsg());
  snprintf(hist, sizeof hist, "%s/history-KINK.csv", out);
  ru_hist h = ru_read_history(hist);
  if (h.n < 1) FAIL("%s: empty history", tag);
  const int r = h.n - 1;
  if (h.node[r] != 2 || fabs(h.t[r] - tend) > 1e-9) FAIL("%s: last row node %lld t %.17g", tag, h.node[r], h.t[r]);
  *u1 = h.u[3 * r];
  *u3 = h.u[3 * r + 2];
  if (!isfinite(*u1) || !isfinite(*u3) || h.u[3 * r + 1] != 0.0) FAIL("%s: bad final displacement", tag);
  ru_free(&h);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const char *dir = ru_tmpdir("t412");
  const double w = exact_w(1e8 * 1e-4, 100.0);
  if (!(w > 0.02 && w < 0.03)) FAIL("exact deflection %g out of the expected range", w);
  double s1, s3, d1, d3;
  run_one(dir, "static", "*STATIC", "0.1, 1", 1, 1.0, &s1, &s3);
  run_one(dir, "dynamic", "*DYNAMIC, ALPHA=-0.1, DIRECT", "1e-3, 0.3", 10, 0.3, &d1, &d3);
  if (fabs(-s3 - w) > 1e-8 * w) FAIL("static kink deflection %.17g, exact SVK %.17g (rel %.3g)", -s3, w, (-s3 - w) / w);
  if (fabs(d3 - s3) > 1e-8 * w) FAIL("dynamic settled u3 %.17g != static %.17g (rel %.3g)", d3, s3, (d3 - s3) / w);
  if (fabs(s1) > 1e-12 || fabs(d1) > 1e-12) FAIL("kink moved sideways: static u1 %g, dynamic u1 %g", s1, d1);
  MPI_Finalize();
  return 0;
}

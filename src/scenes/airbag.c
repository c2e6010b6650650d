/* airbag.c: the study's square airbag (§IV.B): two 1 ft sheets of M3D4 joined along the perimeter.
 *
 * Defaults reproduce the study: 50x50 elements per sheet (5000 elements, 5002 nodes), t = 0.0001 ft,
 * E = 4.32e6 lbf/ft^2, nu = 0.3, 0.6 lbm/ft^3 as mass density, 0.5 lbf/ft^2 internal pressure,
 * wrinkling on, 500 HHT steps of 1e-4 s. Everything is written in SI (exact conversions).
 * Physics choices (docs/SCENES.md): the sheets start coincident and stress-free at z = 0; the
 * mass matrix makes every step well-posed (no prestress needed); six statically determinate
 * constraints at the perimeter mid-points remove the rigid-body motion without any reaction
 * under the self-equilibrated pressure; light mass-proportional damping settles the bag.
 * HHT alpha = -1/3, the most dissipative value of the method: at alpha = -0.1 and 1e-4 s the
 * inflated pillow of the 24x24 and 50x50 bags collapses after 8-22 ms, a numerical instability
 * of the time integration on this nonlinear problem (the 24x24 bag holds with alpha -0.2 or
 * with dt/2 too; experiments/stability/pillow.sh, docs/EXPERIMENTS.md §5b).
 */
#include <math.h>
#include <stdio.h>

#include "error.h"
#include "scene_util.h"

#define AIRBAG_HOURGLASS_AUTO 1e5   /* 1/s: *DAMPING, HOURGLASS= of --auto 1 */

enum { A_N, A_SIDE, A_STEPS, A_DT, A_ALPHA, A_PRESSURE, A_RAMP, A_THICK, A_E, A_NU, A_RHO,
       A_DAMP, A_WRINKLE, A_PRESTRESS, A_OUTFREQ, A_PRINT, A_AUTO, A_ERRTOL, A_DTMAX, A_HOURGLASS, A_NOPT };

static const scene_opt airbag_opts[A_NOPT] = {
    [A_N] = {"n", OPT_EVEN, 50, 2, 4000, 0, 0, "", "elements per sheet side (even: the mid-points are nodes)", NULL},
    [A_SIDE] = {"side", OPT_REAL, SCENE_FT, 0, HUGE_VAL, 1, 0, "m", "side of the square (1 ft)", NULL},
    [A_STEPS] = {"steps", OPT_INT, 500, 1, 1e9, 0, 0, "", "time steps", NULL},
    [A_DT] = {"dt", OPT_REAL, 1e-4, 0, HUGE_VAL, 1, 0, "s", "time increment", NULL},
    [A_ALPHA] = {"alpha", OPT_REAL, -1.0 / 3.0, -1.0 / 3.0, 0, 0, 0, "", "HHT alpha (-1/3: -0.1 lets the 50x50 pillow collapse, docs/SCENES.md)", NULL},
    [A_PRESSURE] = {"pressure", OPT_REAL, 0.5 * SCENE_PSF, 0, HUGE_VAL, 0, 0, "Pa", "internal pressure (0.5 lbf/ft^2)", NULL},
    [A_RAMP] = {"ramp", OPT_REAL, 0, 0, HUGE_VAL, 0, 0, "s", "pressure ramp time (0: applied at once, as the study)", NULL},
    [A_THICK] = {"thickness", OPT_REAL, 3.048e-5, 0, HUGE_VAL, 1, 0, "m", "membrane thickness (0.0001 ft)", NULL},
    [A_E] = {"E", OPT_REAL, 4.32e6 * SCENE_PSF, 0, HUGE_VAL, 1, 0, "Pa", "Young's modulus (4.32e6 lbf/ft^2)", NULL},
    [A_NU] = {"nu", OPT_REAL, 0.3, -1, 0.5, 1, 0, "", "Poisson ratio", NULL},
    [A_RHO] = {"density", OPT_REAL, 0.6 * SCENE_PCF, 0, HUGE_VAL, 1, 0, "kg/m^3", "mass density (0.6 lbm/ft^3)", NULL},
    [A_DAMP] = {"damping", OPT_REAL, 2000, 0, HUGE_VAL, 0, 0, "1/s", "mass-proportional damping d (C = d M)", NULL},
    [A_WRINKLE] = {"wrinkle", OPT_INT, 1, 0, 1, 0, 0, "", "1: wrinkling (*NO COMPRESSION)", NULL},
    [A_PRESTRESS] = {"prestress", OPT_REAL, 0, 0, HUGE_VAL, 0, 0, "Pa", "isotropic initial membrane stress (0: none)", NULL},
    [A_OUTFREQ] = {"output-frequency", OPT_INT, 0, 0, 1e9, 0, 0, "", "VTK frame every n steps (0: none)", NULL},
    [A_PRINT] = {"print", OPT_INT, 10, 0, 1e9, 0, 0, "", "history of nset CENTER every n steps (0: none)", NULL},
    [A_AUTO] = {"auto", OPT_INT, 0, 0, 1, 0, 0, "", "1: automatic increments from --dt (histories every --print x --dt of time); 0: the study's fixed increments (DIRECT)", NULL},
    [A_ERRTOL] = {"error-tol", OPT_REAL, 0, 0, 1, 0, 0, "", "with --auto 1: ERROR TOL of the increments (0: parasol's default)", NULL},
    [A_DTMAX] = {"dt-max", OPT_REAL, 0, 0, HUGE_VAL, 0, 0, "s", "with --auto 1: largest increment (0: the step time)", NULL},
    [A_HOURGLASS] = {"hourglass", OPT_REAL, NAN, 0, HUGE_VAL, 0, 0, "1/s", "hourglass damping rate, *DAMPING HOURGLASS= (auto: 0 with fixed increments, the study's model; 1e5 with --auto 1)", NULL},
};

static int airbag_joined(int i, int j, int nx, int ny)
{
  return i == 0 || j == 0 || i == nx || j == ny;
}

static int airbag_write(const double *v, FILE *out)
{
  const int n = (int)v[A_N];
  const double L = v[A_SIDE];
  char b[5][32];
  scene_sheets s;
  scene_sheets_create(&s, n, n, -0.5 * L, 0.5 * L, -0.5 * L, 0.5 * L, airbag_joined);
  const gidx ne = 2 * (gidx)n * n;
  const int h = n / 2, w = n + 1;

  fprintf(out, "*HEADING\nparasol gen airbag: square airbag of the study (two %s m sheets, %dx%d M3D4 each), SI units\n",
          scene_fmt(b[0], L), n, n);
  fprintf(out, "** Two coincident square sheets at z = 0 joined along the perimeter (shared nodes).\n"
               "** %lld elements (M3D4), %lld nodes. Bottom sheet elements 1..%lld (normal +z),\n"
               "** top sheet %lld..%lld (normal -z): normals point into the bag, so the positive\n"
               "** pressure (acting against the normal) inflates it outward.\n",
          (long long)ne, (long long)s.nnode, (long long)ne / 2, (long long)ne / 2 + 1, (long long)ne);
  fprintf(out, "** Rigid-body motion: six statically determinate constraints at the perimeter\n"
               "** mid-points (u1, u3 at (0, -L/2) and (0, +L/2); u2, u3 at (+L/2, 0)); the pressure\n"
               "** is self-equilibrated, so they carry no reaction and the bag inflates as a free bag.\n");
  scene_sheets_write(&s, out, "M3D4", "ALL");
  scene_write_generate(out, "ELSET", "BAG", 1, ne, 1);
  gidx cb = s.bot[(size_t)h * w + h], ct = s.top[(size_t)h * w + h];
  fprintf(out, "*NSET, NSET=CENTER\n%lld, %lld\n", (long long)cb, (long long)ct);
  gidx ny0 = s.bot[(size_t)h], ny1 = s.bot[(size_t)n * w + h], px = s.bot[(size_t)h * w + n];
  fprintf(out, "*NSET, NSET=MIDPOINTS\n%lld, %lld, %lld, %lld\n", (long long)ny0, (long long)ny1,
          (long long)px, (long long)s.bot[(size_t)h * w]);

  fprintf(out, "*MATERIAL, NAME=FABRIC\n*ELASTIC\n%s, %s\n*DENSITY\n%s\n", scene_fmt(b[0], v[A_E]),
          scene_fmt(b[1], v[A_NU]), scene_fmt(b[2], v[A_RHO]));
  /* the automatic variant damps the M3D4's hourglass velocity (docs/SCENES.md: 2.2x fewer Newton
   * iterations on the inflation, within 6e-4 of the study's model's reference history) */
  const double hg = isnan(v[A_HOURGLASS]) ? (v[A_AUTO] > 0 ? AIRBAG_HOURGLASS_AUTO : 0.0) : v[A_HOURGLASS];
  if (v[A_DAMP] > 0 || hg > 0) {
    fputs("*DAMPING", out);
    if (v[A_DAMP] > 0) fprintf(out, ", ALPHA=%s", scene_fmt(b[0], v[A_DAMP]));
    if (hg > 0) fprintf(out, ", HOURGLASS=%s", scene_fmt(b[0], hg));
    fputc('\n', out);
  }
  if (v[A_WRINKLE] > 0) fprintf(out, "*NO COMPRESSION\n");
  fprintf(out, "*MEMBRANE SECTION, ELSET=BAG, MATERIAL=FABRIC\n%s\n", scene_fmt(b[0], v[A_THICK]));
  fprintf(out, "*BOUNDARY\n%lld, 1, 1\n%lld, 3, 3\n%lld, 1, 1\n%lld, 3, 3\n%lld, 2, 3\n",
          (long long)ny0, (long long)ny0, (long long)ny1, (long long)ny1, (long long)px);
  if (v[A_PRESTRESS] > 0)
    fprintf(out, "*INITIAL CONDITIONS, TYPE=STRESS\nBAG, %s\n", scene_fmt(b[0], v[A_PRESTRESS]));
  double T = v[A_STEPS] * v[A_DT];
  if (v[A_RAMP] > 0) {
    double r = v[A_RAMP];
    fprintf(out, "*AMPLITUDE, NAME=RAMP\n0, 0, %s, 1", scene_fmt(b[0], r));
    if (T > r) fprintf(out, ", %s, 1", scene_fmt(b[1], T));
    fputc('\n', out);
  }
  fprintf(out, "*STEP, NLGEOM\n");
  scene_write_dynamic(out, v[A_ALPHA], v[A_DT], v[A_STEPS], (int)v[A_AUTO], v[A_ERRTOL], 0, v[A_DTMAX]);
  fprintf(out, "*DLOAD%s\nBAG, P, %s\n", v[A_RAMP] > 0 ? ", AMPLITUDE=RAMP" : "",
          scene_fmt(b[0], v[A_PRESSURE]));
  if (v[A_OUTFREQ] > 0) fprintf(out, "*OUTPUT, FREQUENCY=%d\n", (int)v[A_OUTFREQ]);
  if (v[A_PRINT] > 0) scene_write_print(out, "CENTER", (int)v[A_PRINT], v[A_DT], (int)v[A_AUTO]);
  fprintf(out, "*END STEP\n");
  scene_sheets_destroy(&s);
  return PS_OK;
}

const scene_def scene_airbag_def = {
    "airbag", "the study's 1 ft square airbag: 2 sheets of n x n M3D4, inflation by HHT-alpha",
    airbag_opts, A_NOPT, airbag_write};

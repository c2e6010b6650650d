/* g12.c: a G12-like round parachute (the study's §IV.C): canopy, reinforcement, lines, payload.
 *
 * Flat circular canopy (radius 9.75 m, vent radius 0.5 m) of 64 gores, each `across` x `radial`
 * M3D9 (default 2 x 17: 2176 membranes); radial reinforcement cords along the 64 seams and a skirt
 * band (T3D2, two per element edge), 64 suspension lines of 15.61 m (10 T3D2 each) from the seam
 * ends at the skirt to the confluence point; the 9785.6 N payload as 9 MASS elements at the
 * confluence node. Deck order: membranes, then cables, then masses (as the study, so `block`
 * reproduces its imbalance). Defaults give 2176 M3D9 / 3072 T3D2 / 9 MASS / 9537 nodes against
 * the study's 2182 / 3037 / 9 / 9633.
 * Set-up (docs/SCENES.md): the canopy starts flat at z = h = sqrt(15.61^2 - 9.75^2) above the
 * confluence at the origin, lines straight and stress-free. Constant follower pressure 23.94 Pa
 * (ramped over --ramp s) inflates it (+z; canopy normals -z, positive p acts against them), gravity
 * along -z, linear drag on the lines. --hold 1 (default) holds the confluence as in a wind tunnel
 * with the air moving up at --air-speed: steady state = inflated canopy at rest on taut lines.
 * --hold 0 lets it fall: the line drag then stands in for the canopy drag the constant pressure
 * lacks, and the steady state is a descent at v = (W - F_p)/(c L_lines).
 */
#include <math.h>
#include <stdio.h>

#include "error.h"
#include "scene_util.h"

enum { G_GORES, G_ACROSS, G_RADIAL, G_LINESEG, G_RADIUS, G_VENT, G_LINELEN, G_THICK, G_E, G_NU,
       G_RHO, G_AREA, G_PAYLOAD, G_G, G_PRESSURE, G_RAMP, G_HOLD, G_DRAG, G_AIR, G_DAMP, G_BETA,
       G_STEPS, G_DT, G_ALPHA, G_OUTFREQ, G_PRINT, G_AUTO, G_ERRTOL, G_DTMIN, G_DTMAX, G_NOPT };

static const scene_opt g12_opts[G_NOPT] = {
    [G_GORES] = {"gores", OPT_INT, 64, 3, 100000, 0, 0, "", "gores (and suspension lines)", NULL},
    [G_ACROSS] = {"across", OPT_INT, 2, 1, 1000, 0, 0, "", "M3D9 across one gore", NULL},
    [G_RADIAL] = {"radial", OPT_INT, 17, 1, 100000, 0, 0, "", "M3D9 from vent to skirt", NULL},
    [G_LINESEG] = {"line-elements", OPT_INT, 10, 1, 100000, 0, 0, "", "T3D2 per suspension line", NULL},
    [G_RADIUS] = {"radius", OPT_REAL, 9.7536, 0, HUGE_VAL, 1, 0, "m", "flat canopy radius (32 ft)", NULL},
    [G_VENT] = {"vent", OPT_REAL, 0.5, 0, HUGE_VAL, 1, 0, "m", "vent radius (< radius)", NULL},
    [G_LINELEN] = {"line-length", OPT_REAL, 15.60576, 0, HUGE_VAL, 1, 0, "m", "suspension line length (51.2 ft; > radius)", NULL},
    [G_THICK] = {"thickness", OPT_REAL, 3.048e-4, 0, HUGE_VAL, 1, 0, "m", "fabric thickness (0.001 ft)", NULL},
    [G_E] = {"E", OPT_REAL, 4.32e6 * SCENE_PSF, 0, HUGE_VAL, 1, 0, "Pa", "Young's modulus, fabric and cords", NULL},
    [G_NU] = {"nu", OPT_REAL, 0.3, -1, 0.5, 1, 0, "", "Poisson ratio", NULL},
    [G_RHO] = {"density", OPT_REAL, 0.6 * SCENE_PCF, 0, HUGE_VAL, 1, 0, "kg/m^3", "mass density, all materials (0.6 lbm/ft^3)", NULL},
    [G_AREA] = {"line-area", OPT_REAL, 5e-4 * SCENE_FT * SCENE_FT, 0, HUGE_VAL, 1, 0, "m^2", "cord and line cross-section (0.0005 ft^2)", NULL},
    [G_PAYLOAD] = {"payload", OPT_REAL, 9785.6, 0, HUGE_VAL, 0, 0, "N", "payload weight (9 MASS elements)", NULL},
    [G_G] = {"g", OPT_REAL, 9.81, 0, HUGE_VAL, 1, 0, "m/s^2", "gravity, along -z", NULL},
    [G_PRESSURE] = {"pressure", OPT_REAL, 0.5 * SCENE_PSF, 0, HUGE_VAL, 0, 0, "Pa", "canopy pressure (0.5 lbf/ft^2)", NULL},
    [G_RAMP] = {"ramp", OPT_REAL, 0.5, 0, HUGE_VAL, 0, 0, "s", "pressure ramp time (0: at once)", NULL},
    [G_HOLD] = {"hold", OPT_INT, 1, 0, 1, 0, 0, "", "1: confluence held (wind tunnel), 0: free descent", NULL},
    [G_DRAG] = {"drag", OPT_REAL, NAN, 0, HUGE_VAL, 0, 0, "N s/m^2", "line drag per length c (auto: hold 0.05, descent 1)", NULL},
    [G_AIR] = {"air-speed", OPT_REAL, NAN, -HUGE_VAL, HUGE_VAL, 0, 0, "m/s", "upward air speed (auto: hold 8.5, descent 0)", NULL},
    [G_DAMP] = {"damping", OPT_REAL, 2, 0, HUGE_VAL, 0, 0, "1/s", "mass-proportional damping of fabric and cords", NULL},
    [G_BETA] = {"beta", OPT_REAL, 1e-4, 0, HUGE_VAL, 0, 0, "s", "stiffness-proportional (Kelvin-Voigt) damping of fabric and cords, *DAMPING BETA (0: none; docs/SCENES.md)", NULL},
    [G_STEPS] = {"steps", OPT_INT, 6000, 1, 1e9, 0, 0, "", "time steps", NULL},
    [G_DT] = {"dt", OPT_REAL, 1e-3, 0, HUGE_VAL, 1, 0, "s", "time increment", NULL},
    [G_ALPHA] = {"alpha", OPT_REAL, -1.0 / 3.0, -1.0 / 3.0, 0, 0, 0, "", "HHT alpha (-1/3: with -0.1 the opening pumps energy into the fabric, docs/SCENES.md)", NULL},
    [G_OUTFREQ] = {"output-frequency", OPT_INT, 0, 0, 1e9, 0, 0, "", "VTK frame every n steps (with --auto 1: every n x --dt of time; 0: none)", NULL},
    [G_PRINT] = {"print", OPT_INT, 100, 0, 1e9, 0, 0, "", "history of nset MONITOR every n steps (0: none)", NULL},
    [G_AUTO] = {"auto", OPT_INT, 1, 0, 1, 0, 0, "", "1: automatic increments from --dt over --steps x --dt (histories every --print x --dt of time); 0: the study's fixed increments (DIRECT)", NULL},
    [G_ERRTOL] = {"error-tol", OPT_REAL, 0.05, 0, 1, 0, 0, "", "with --auto 1: ERROR TOL (0: parasol's default, 1e-2)", NULL},
    [G_DTMIN] = {"dt-min", OPT_REAL, 1e-5, 0, HUGE_VAL, 0, 0, "s", "with --auto 1: smallest increment (0: parasol's default)", NULL},
    [G_DTMAX] = {"dt-max", OPT_REAL, 0, 0, HUGE_VAL, 0, 0, "s", "with --auto 1: largest increment (0: the step time)", NULL},
};

/* *DAMPING with the mass- and stiffness-proportional parts that are not 0 (none: no line) */
static void write_damping(FILE *out, const double *v)
{
  if (!(v[G_DAMP] > 0) && !(v[G_BETA] > 0)) return;
  char b[32];
  fputs("*DAMPING", out);
  if (v[G_DAMP] > 0) fprintf(out, ", ALPHA=%s", scene_fmt(b, v[G_DAMP]));
  if (v[G_BETA] > 0) fprintf(out, ", BETA=%s", scene_fmt(b, v[G_BETA]));
  fputc('\n', out);
}

/* The canopy grid, the counts and the derived loads, shared by the deck's sections. */
typedef struct {
  int G, nc, nr, nl, hold;
  double R, rv, Ll, drag, air, h;
  gidx C, K;            /* canopy grid: C around, K+1 radial */
  gidx ncan, nlin, conf;
  gidx nmem, nrad, nskirt, nline, ncab;
} g12_geom;

/* Canopy grid node at column c (around, taken modulo C) and ring k (vent = 0). */
static gidx g12_canopy_node(const g12_geom *g, gidx c, gidx k) { return 1 + k * g->C + (c % g->C); }

/* The options' consistency (vent inside the canopy, lines longer than its radius). */
static int g12_check(const double *v)
{
  const double R = v[G_RADIUS], rv = v[G_VENT], Ll = v[G_LINELEN];
  char b[2][32];
  if (!(rv < R))
    return ps_error(PS_EUSAGE, "gen g12: --vent must be < --radius, got vent %s and radius %s",
                    scene_fmt(b[0], rv), scene_fmt(b[1], R));
  if (!(Ll > R))
    return ps_error(PS_EUSAGE, "gen g12: --line-length must be > --radius, got %s and %s",
                    scene_fmt(b[0], Ll), scene_fmt(b[1], R));
  return PS_OK;
}

/* The grid, counts, drag and air speed (the automatic ones by --hold) from the options. */
static void g12_geom_init(const double *v, g12_geom *g)
{
  g->G = (int)v[G_GORES]; g->nc = (int)v[G_ACROSS]; g->nr = (int)v[G_RADIAL]; g->nl = (int)v[G_LINESEG];
  g->R = v[G_RADIUS]; g->rv = v[G_VENT]; g->Ll = v[G_LINELEN];
  g->hold = (int)v[G_HOLD];
  g->drag = isnan(v[G_DRAG]) ? (g->hold ? 0.05 : 1.0) : v[G_DRAG];
  g->air = isnan(v[G_AIR]) ? (g->hold ? 8.5 : 0.0) : v[G_AIR];
  g->C = (gidx)g->G * 2 * g->nc; g->K = 2 * (gidx)g->nr;
  g->ncan = g->C * (g->K + 1); g->nlin = (gidx)g->G * (g->nl - 1); g->conf = g->ncan + g->nlin + 1;
  g->nmem = (gidx)g->G * g->nc * g->nr; g->nrad = (gidx)g->G * g->K; g->nskirt = g->C;
  g->nline = (gidx)g->G * g->nl;
  g->ncab = g->nrad + g->nskirt + g->nline;
  g->h = sqrt(g->Ll * g->Ll - g->R * g->R);
}

/* *HEADING and the comment lines: counts, set-up, steady state, weights. */
static void g12_write_heading(FILE *out, const double *v, const g12_geom *g)
{
  char b[2][32];
  const double R = g->R, rv = g->rv;
  const double Wc = v[G_RHO] * v[G_THICK] * SCENE_PI * (R * R - rv * rv) * v[G_G];
  fprintf(out, "*HEADING\nparasol gen g12: G12-like round parachute, %d gores, canopy radius %s m, lines %s m\n",
          g->G, scene_fmt(b[0], R), scene_fmt(b[1], g->Ll));
  fprintf(out, "** counts: %lld M3D9 membranes, %lld T3D2 cables (%lld radial, %lld skirt, %lld line), 9 MASS,\n"
               "** %lld nodes, %lld equations (study: 2182 M3D9, 3037 T3D2, 9 MASS, 9633 nodes, 28899 equations)\n",
          (long long)g->nmem, (long long)g->ncab, (long long)g->nrad, (long long)g->nskirt, (long long)g->nline,
          (long long)g->conf, 3 * (long long)g->conf);
  fprintf(out, "** Deck order: membranes, cables, masses. Canopy flat at z = %s m, confluence at the origin;\n"
               "** canopy normals -z, so the positive pressure pushes it up (+z). Gravity along -z.\n",
          scene_fmt(b[0], g->h));
  if (g->hold)
    fprintf(out, "** Wind tunnel: confluence held, air moving +z at %s m/s past the lines (drag c = %s N s/m^2).\n"
                 "** Steady state: inflated canopy at rest on taut lines; the confluence reaction balances\n"
                 "** the pressure resultant + line drag - weight (payload mass sits on the held node).\n",
            scene_fmt(b[0], g->air), scene_fmt(b[1], g->drag));
  else
    fprintf(out, "** Free descent in still air: line drag c = %s N s/m^2 stands in for the canopy drag; steady\n"
                 "** state is a descent at v = (W - F_p)/(c * %s m of line), F_p the pressure resultant.\n",
            scene_fmt(b[0], g->drag), scene_fmt(b[1], g->G * g->Ll));
  fprintf(out, "** fabric weight %s N, payload %s N\n", scene_fmt(b[0], Wc), scene_fmt(b[1], v[G_PAYLOAD]));
}

/* *NODE: the flat canopy ring by ring from the vent, the line nodes gore by gore, the confluence. */
static void g12_write_nodes(FILE *out, const g12_geom *g)
{
  const int G = g->G, nl = g->nl;
  const gidx C = g->C, K = g->K;
  const double R = g->R, rv = g->rv, h = g->h;
  fprintf(out, "*NODE, NSET=ALL\n");
  for (gidx k = 0; k <= K; k++) {
    double r = k == K ? R : rv + (R - rv) * (double)k / (double)K;
    for (gidx c = 0; c < C; c++) {
      double th = 2 * SCENE_PI * (double)c / (double)C;
      scene_write_node(out, g12_canopy_node(g, c, k), r * cos(th), r * sin(th), h);
    }
  }
  for (int gi = 0; gi < G; gi++) {
    double th = 2 * SCENE_PI * gi / G, x = R * cos(th), y = R * sin(th);
    for (int s = 1; s < nl; s++) {
      double f = 1 - (double)s / nl;
      scene_write_node(out, g->ncan + (gidx)gi * (nl - 1) + s, f * x, f * y, f * h);
    }
  }
  scene_write_node(out, g->conf, 0, 0, 0);
}

/* *ELEMENT: canopy M3D9, radial cords, skirt band, lines (T3D2), payload MASS, in deck order. */
static void g12_write_elements(FILE *out, const g12_geom *g)
{
  const int G = g->G, nc = g->nc, nl = g->nl;
  const gidx C = g->C, K = g->K;
  gidx eid = 0;
  fprintf(out, "*ELEMENT, TYPE=M3D9, ELSET=CANOPY\n");
  for (gidx k = 0; k < K; k += 2)
    for (gidx c = 0; c < C; c += 2) {
      gidx e[9] = {g12_canopy_node(g, c, k), g12_canopy_node(g, c + 2, k), g12_canopy_node(g, c + 2, k + 2),
                   g12_canopy_node(g, c, k + 2), g12_canopy_node(g, c + 1, k), g12_canopy_node(g, c + 2, k + 1),
                   g12_canopy_node(g, c + 1, k + 2), g12_canopy_node(g, c, k + 1), g12_canopy_node(g, c + 1, k + 1)};
      scene_write_elem(out, ++eid, e, 9);
    }
  fprintf(out, "*ELEMENT, TYPE=T3D2, ELSET=RADIALS\n");
  for (int gi = 0; gi < G; gi++)
    for (gidx k = 0; k < K; k++) {
      gidx e[2] = {g12_canopy_node(g, (gidx)gi * 2 * nc, k), g12_canopy_node(g, (gidx)gi * 2 * nc, k + 1)};
      scene_write_elem(out, ++eid, e, 2);
    }
  fprintf(out, "*ELEMENT, TYPE=T3D2, ELSET=SKIRT\n");
  for (gidx c = 0; c < C; c++) {
    gidx e[2] = {g12_canopy_node(g, c, K), g12_canopy_node(g, c + 1, K)};
    scene_write_elem(out, ++eid, e, 2);
  }
  fprintf(out, "*ELEMENT, TYPE=T3D2, ELSET=LINES\n");
  for (int gi = 0; gi < G; gi++) {
    gidx prev = g12_canopy_node(g, (gidx)gi * 2 * nc, K);
    for (int s = 1; s <= nl; s++) {
      gidx next = s == nl ? g->conf : g->ncan + (gidx)gi * (nl - 1) + s;
      gidx e[2] = {prev, next};
      scene_write_elem(out, ++eid, e, 2);
      prev = next;
    }
  }
  fprintf(out, "*ELEMENT, TYPE=MASS, ELSET=PAYLOAD\n");
  for (int i = 0; i < 9; i++) fprintf(out, "%lld, %lld\n", (long long)++eid, (long long)g->conf);
}

/* *NSET NAME: the seam nodes (one per gore) of canopy ring k, 16 per line. */
static void g12_write_seam_set(FILE *out, const g12_geom *g, const char *name, gidx k)
{
  fprintf(out, "*NSET, NSET=%s\n", name);
  for (int gi = 0; gi < g->G; gi++)
    fprintf(out, "%lld%s", (long long)g12_canopy_node(g, (gidx)gi * 2 * g->nc, k),
            (gi + 1) % 16 == 0 || gi + 1 == g->G ? "\n" : ", ");
}

/* *NSET: confluence, monitor, seam ends, skirt and vent edges. */
static void g12_write_nsets(FILE *out, const g12_geom *g)
{
  const gidx C = g->C, K = g->K, conf = g->conf;
  fprintf(out, "*NSET, NSET=CONFLUENCE\n%lld\n", (long long)conf);
  fprintf(out, "*NSET, NSET=MONITOR\n%lld, %lld, %lld\n", (long long)g12_canopy_node(g, 0, 0),
          (long long)g12_canopy_node(g, 0, K), (long long)conf);
  /* the seam ends at the skirt and at the vent: skirt radius (axisymmetry) and apex height */
  g12_write_seam_set(out, g, "SEAMS", K);
  g12_write_seam_set(out, g, "VENT", 0);
  /* the whole skirt and vent edges, in order around: the pressure's resultant is p times the
   * vector area they enclose (experiments/opening) */
  scene_write_generate(out, "NSET", "RIM", g12_canopy_node(g, 0, K), g12_canopy_node(g, C - 1, K), 1);
  scene_write_generate(out, "NSET", "HOLE", g12_canopy_node(g, 0, 0), g12_canopy_node(g, C - 1, 0), 1);
}

/* Materials, sections, the payload's mass, the held confluence and the pressure ramp. */
static void g12_write_model_data(FILE *out, const double *v, const g12_geom *g)
{
  char b[3][32];
  fprintf(out, "*MATERIAL, NAME=FABRIC\n*ELASTIC\n%s, %s\n*DENSITY\n%s\n", scene_fmt(b[0], v[G_E]),
          scene_fmt(b[1], v[G_NU]), scene_fmt(b[2], v[G_RHO]));
  write_damping(out, v);
  fprintf(out, "*NO COMPRESSION\n");
  fprintf(out, "*MATERIAL, NAME=CORD\n*ELASTIC\n%s, %s\n*DENSITY\n%s\n", scene_fmt(b[0], v[G_E]),
          scene_fmt(b[1], v[G_NU]), scene_fmt(b[2], v[G_RHO]));
  write_damping(out, v);
  fprintf(out, "*NO COMPRESSION\n");
  fprintf(out, "*MEMBRANE SECTION, ELSET=CANOPY, MATERIAL=FABRIC\n%s\n", scene_fmt(b[0], v[G_THICK]));
  const char *cab[3] = {"RADIALS", "SKIRT", "LINES"};
  for (int i = 0; i < 3; i++)
    fprintf(out, "*SOLID SECTION, ELSET=%s, MATERIAL=CORD\n%s\n", cab[i], scene_fmt(b[0], v[G_AREA]));
  double mass = v[G_PAYLOAD] / v[G_G];
  fprintf(out, "*MASS, ELSET=PAYLOAD\n%s\n", scene_fmt(b[0], mass / 9));
  if (g->hold) fprintf(out, "*BOUNDARY\nCONFLUENCE, 1, 3\n");
  const double T = v[G_STEPS] * v[G_DT];
  if (v[G_RAMP] > 0) {
    fprintf(out, "*AMPLITUDE, NAME=RAMP\n0, 0, %s, 1", scene_fmt(b[0], v[G_RAMP]));
    if (T > v[G_RAMP]) fprintf(out, ", %s, 1", scene_fmt(b[1], T));
    fputc('\n', out);
  }
}

/* *STEP: the increments, pressure, gravity, line drag, output and histories. */
static void g12_write_step(FILE *out, const double *v, const g12_geom *g)
{
  char b[2][32];
  fprintf(out, "*STEP, NLGEOM\n");
  scene_write_dynamic(out, v[G_ALPHA], v[G_DT], v[G_STEPS], (int)v[G_AUTO], v[G_ERRTOL], v[G_DTMIN], v[G_DTMAX]);
  fprintf(out, "*DLOAD%s\nCANOPY, P, %s\n", v[G_RAMP] > 0 ? ", AMPLITUDE=RAMP" : "",
          scene_fmt(b[0], v[G_PRESSURE]));
  {
    fprintf(out, "*DLOAD\n");
    const char *all[5] = {"CANOPY", "RADIALS", "SKIRT", "LINES", "PAYLOAD"};
    for (int i = 0; i < 5; i++) fprintf(out, "%s, GRAV, %s, 0, 0, -1\n", all[i], scene_fmt(b[0], v[G_G]));
  }
  if (g->drag > 0)
    fprintf(out, "*DLOAD\nLINES, DRAG, %s, 0, 0, %s\n", scene_fmt(b[0], g->drag), scene_fmt(b[1], g->air));
  if (v[G_OUTFREQ] > 0 && v[G_AUTO]) fprintf(out, "*OUTPUT, TIME INTERVAL=%.15g\n", v[G_OUTFREQ] * v[G_DT]);
  else if (v[G_OUTFREQ] > 0) fprintf(out, "*OUTPUT, FREQUENCY=%d\n", (int)v[G_OUTFREQ]);
  if (v[G_PRINT] > 0) {
    scene_write_print(out, "MONITOR", (int)v[G_PRINT], v[G_DT], (int)v[G_AUTO]);
    scene_write_print(out, "SEAMS", (int)v[G_PRINT], v[G_DT], (int)v[G_AUTO]);
    scene_write_print(out, "VENT", (int)v[G_PRINT], v[G_DT], (int)v[G_AUTO]);
    scene_write_print(out, "RIM", (int)v[G_PRINT], v[G_DT], (int)v[G_AUTO]);
    scene_write_print(out, "HOLE", (int)v[G_PRINT], v[G_DT], (int)v[G_AUTO]);
    /* the riser force: the confluence's reaction, every increment (the opening-shock curve) */
    if (v[G_HOLD] > 0) fprintf(out, "*NODE PRINT, NSET=CONFLUENCE\nRF\n");
  }
  fprintf(out, "*END STEP\n");
}

static int g12_write(const double *v, FILE *out)
{
  CALL(g12_check(v));
  g12_geom g;
  g12_geom_init(v, &g);
  g12_write_heading(out, v, &g);
  g12_write_nodes(out, &g);
  g12_write_elements(out, &g);
  g12_write_nsets(out, &g);
  g12_write_model_data(out, v, &g);
  g12_write_step(out, v, &g);
  return PS_OK;
}

const scene_def scene_g12_def = {
    "g12", "G12-like round parachute: M3D9 canopy, T3D2 cords and lines, MASS payload (study 4.C)",
    g12_opts, G_NOPT, g12_write};

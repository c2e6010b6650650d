/* t601_scene_airbag.c: the study's airbag deck: 5000 M3D4 / 5002 nodes, perimeter shared, a closed
 * consistently oriented surface of area 2 L^2 whose normals point inward (so the positive pressure
 * pushes each sheet away from the mid-plane), statically determinate rigid-body constraints, and
 * the study's material, load and step in SI. */
#include "t600_scenetest.h"

#define ARGS(...) (int)(sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

static void check_airbag(int n, int argc, char **argv)
{
  td_deck d;
  int rc = td_gen(&d, "airbag", argc, argv);
  T_CHECK(rc == 0, "gen airbag: %s", ps_errmsg());
  if (rc) return;
  const double L = 0.3048, tol = 1e-12;
  T_CHECK(td_count_type(&d, "M3D4") == 2 * n * n && d.nel == 2 * n * n, "n=%d: %d elements", n, d.nel);
  T_CHECK(d.nnode == 2 * (n + 1) * (n + 1) - 4 * n, "n=%d: %lld nodes", n, d.nnode);
  /* perimeter shared: nodes used by both sheets are exactly those on the square's edge */
  char *use = calloc((size_t)d.maxid + 1, 1);
  for (int e = 0; e < d.nel; e++)
    for (int a = 0; a < 4; a++) use[d.el[e].n[a]] |= strcasecmp(d.el[e].elset, "TOP") == 0 ? 2 : 1;
  int shared = 0, bad = 0;
  for (long long id = 1; id <= d.maxid; id++) {
    if (!d.has[id]) continue;
    const double *x = td_x(&d, id);
    int edge = fabs(fabs(x[0]) - L / 2) < tol || fabs(fabs(x[1]) - L / 2) < tol;
    shared += use[id] == 3;
    bad += edge != (use[id] == 3);
    bad += x[2] != 0 || fabs(x[0]) > L / 2 + tol || fabs(x[1]) > L / 2 + tol;
  }
  T_CHECK(shared == 4 * n && bad == 0, "n=%d: %d shared nodes (want %d), %d misplaced", n, shared, 4 * n, bad);
  free(use);
  /* closed and consistently oriented: every edge once in each direction */
  int dup;
  int open = td_open_edges(&d, NULL, &dup, NULL);
  T_CHECK(open == 0 && dup == 0, "n=%d: %d open and %d doubled directed edges", n, open, dup);
  /* area and orientation: force -p n must point away from the mid-plane: +z on TOP, -z on BOTTOM */
  double area = 0;
  int wrong = 0;
  for (int e = 0; e < d.nel; e++) {
    double av[3];
    td_area_vector(&d, &d.el[e], av);
    area += sqrt(av[0] * av[0] + av[1] * av[1] + av[2] * av[2]);
    int top = strcasecmp(d.el[e].elset, "TOP") == 0;
    double fz = -av[2]; /* -p n dA with p > 0 */
    wrong += top ? !(fz > 0) : !(fz < 0);
  }
  T_CHECK(fabs(area - 2 * L * L) < 1e-12 * L * L, "n=%d: area %.17g, want %.17g", n, area, 2 * L * L);
  T_CHECK(wrong == 0, "n=%d: %d elements whose pressure pushes towards the mid-plane", n, wrong);
  /* an inflated-lens perturbation: -n must still point outward (away from the bag centre) */
  double eps = 0.01 * L;
  for (int pass = 0; pass < 1; pass++) {
    int inward = 0;
    double *z = calloc((size_t)d.maxid + 1, sizeof *z);
    for (int e = 0; e < d.nel; e++) {
      int top = strcasecmp(d.el[e].elset, "TOP") == 0;
      for (int a = 0; a < 4; a++) {
        long long id = d.el[e].n[a];
        const double *x = td_x(&d, id);
        double b = (L * L / 4 - x[0] * x[0]) * (L * L / 4 - x[1] * x[1]) / (L * L * L * L / 16);
        z[id] = (top ? 1 : -1) * eps * b;
      }
    }
    for (int e = 0; e < d.nel; e++) {
      double av[3] = {0, 0, 0}, c[3] = {0, 0, 0}, p[4][3];
      for (int a = 0; a < 4; a++) {
        const double *x = td_x(&d, d.el[e].n[a]);
        p[a][0] = x[0]; p[a][1] = x[1]; p[a][2] = z[d.el[e].n[a]];
        for (int k = 0; k < 3; k++) c[k] += 0.25 * p[a][k];
      }
      double d1[3], d2[3];
      for (int k = 0; k < 3; k++) { d1[k] = p[2][k] - p[0][k]; d2[k] = p[3][k] - p[1][k]; }
      av[0] = d1[1] * d2[2] - d1[2] * d2[1];
      av[1] = d1[2] * d2[0] - d1[0] * d2[2];
      av[2] = d1[0] * d2[1] - d1[1] * d2[0];
      inward += !(-(av[0] * c[0] + av[1] * c[1] + av[2] * c[2]) > 0);
    }
    T_CHECK(inward == 0, "n=%d: on the lens, %d elements have the pressure pointing inward", n, inward);
    free(z);
  }
  /* boundary conditions: 6 single-dof constraints on perimeter mid-points, removing all rigid motion */
  char lines[64][128];
  int nl = td_data_lines(&d, "BOUNDARY", lines, 64);
  long long node[64];
  int dof[64], nc = 0;
  for (int i = 0; i < nl; i++) {
    long long id;
    int a, b;
    T_CHECK(sscanf(lines[i], "%lld , %d , %d", &id, &a, &b) == 3, "boundary line '%s'", lines[i]);
    for (int k = a; k <= b && nc < 64; k++) { node[nc] = id; dof[nc] = k; nc++; }
    const double *x = td_x(&d, id);
    T_CHECK((fabs(x[0]) < tol && fabs(fabs(x[1]) - L / 2) < tol) || (fabs(x[1]) < tol && fabs(fabs(x[0]) - L / 2) < tol),
            "constrained node %lld at (%g, %g) is not a perimeter mid-point", id, x[0], x[1]);
  }
  T_CHECK(nc == 6 && td_rigid_rank(&d, node, dof, nc) == 6, "n=%d: %d constraints of rigid rank %d", n, nc,
          td_rigid_rank(&d, node, dof, nc));
  /* CENTER: one node per sheet at the origin */
  td_set *c = td_find_set(&d, "CENTER", 0);
  T_CHECK(c && c->n == 2, "CENTER set");
  if (c && c->n == 2) {
    const double *x0 = td_x(&d, c->ids[0]), *x1 = td_x(&d, c->ids[1]);
    T_CHECK(c->ids[0] != c->ids[1] && fabs(x0[0]) + fabs(x0[1]) + fabs(x1[0]) + fabs(x1[1]) < tol, "CENTER nodes");
  }
  td_free(&d);
}

int main(void)
{
  check_airbag(50, 0, NULL);
  check_airbag(4, ARGS("--n", "4"));
  check_airbag(10, ARGS("--n", "10", "--side", "0.3048"));

  td_deck d;
  T_CHECK(td_gen(&d, "airbag", 0, NULL) == 0, "%s", ps_errmsg());
  /* the study's data in SI */
  double E = td_data_num(&d, "ELASTIC", 0), nu = td_data_num(&d, "ELASTIC", 1);
  T_CHECK(fabs(E - 2.068e8) < 1e-3 * 2.068e8 && nu == 0.3, "E %g nu %g", E, nu);
  T_CHECK(fabs(td_data_num(&d, "DENSITY", 0) - 9.61) < 0.01, "density %g", td_data_num(&d, "DENSITY", 0));
  T_CHECK(td_data_num(&d, "MEMBRANE SECTION", 0) == 3.048e-5, "thickness %g", td_data_num(&d, "MEMBRANE SECTION", 0));
  T_CHECK(td_data_num(&d, "DYNAMIC", 0) == 1e-4 && fabs(td_data_num(&d, "DYNAMIC", 1) - 0.05) < 1e-15,
          "dt %g total %g", td_data_num(&d, "DYNAMIC", 0), td_data_num(&d, "DYNAMIC", 1));
  T_CHECK(td_keyword(&d, "NO COMPRESSION", 0) != NULL, "wrinkling must be on");
  T_CHECK(td_keyword(&d, "INITIAL CONDITIONS", 0) == NULL, "no prestress by default");
  {
    /* HHT alpha -1/3 (docs/SCENES.md: -0.1 lets the pillow collapse), written to round-trip */
    const char *al = strstr(td_keyword(&d, "DYNAMIC", 0)->line, "ALPHA=");
    T_CHECK(al && strtod(al + 6, NULL) == -1.0 / 3.0, "HHT alpha -1/3: '%s'", td_keyword(&d, "DYNAMIC", 0)->line);
  }
  char lines[4][128];
  T_CHECK(td_data_lines(&d, "DLOAD", lines, 4) == 1, "one DLOAD line");
  double p = 0;
  T_CHECK(sscanf(lines[0], "BAG, P, %lf", &p) == 1 && fabs(p - 23.94) < 1e-3, "pressure line '%s'", lines[0]);
  td_free(&d);
  /* options reach the deck */
  T_CHECK(td_gen(&d, "airbag", ARGS("--n", "2", "--wrinkle", "0", "--prestress", "5", "--steps", "7", "--dt", "0.5",
                                    "--damping", "0")) == 0, "%s", ps_errmsg());
  T_CHECK(td_keyword(&d, "NO COMPRESSION", 0) == NULL && td_keyword(&d, "DAMPING", 0) == NULL, "wrinkle/damping off");
  T_CHECK(td_data_num(&d, "INITIAL CONDITIONS", 1) == 5, "prestress");
  T_CHECK(td_data_num(&d, "DYNAMIC", 1) == 3.5, "total time");
  td_free(&d);
  return t_fail ? 1 : 0;
}

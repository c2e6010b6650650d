/* t604_scene_classic.c: the classic square airbag: quarter (symmetry) and full models, counts,
 * side = diagonal / sqrt 2, joined edges, inward normals, symmetry sets on their planes, CENTER on
 * the top sheet, static and dynamic variants. */
#include "t600_scenetest.h"

#define ARGS(...) (int)(sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

static void check_bag(int quarter, int n, int argc, char **argv)
{
  td_deck d;
  int rc = td_gen(&d, "airbag-classic", argc, argv);
  T_CHECK(rc == 0, "gen airbag-classic: %s", ps_errmsg());
  if (rc) return;
  const double L = 1.2 / sqrt(2.0), tol = 1e-12;
  int m = quarter ? n : 2 * n, joined = quarter ? 2 * m + 1 : 4 * m;
  T_CHECK(d.nel == 2 * m * m && td_count_type(&d, "M3D4") == d.nel, "%d elements", d.nel);
  T_CHECK(d.nnode == 2 * (m + 1) * (m + 1) - joined, "%lld nodes", d.nnode);
  double area = 0;
  int wrong = 0;
  for (int e = 0; e < d.nel; e++) {
    double av[3];
    td_area_vector(&d, &d.el[e], av);
    area += fabs(av[2]);
    int top = !strcasecmp(d.el[e].elset, "TOP");
    wrong += top ? !(-av[2] > 0) : !(-av[2] < 0);
  }
  double want = quarter ? 2 * L * L / 4 : 2 * L * L;
  T_CHECK(fabs(area - want) < 1e-12 * want, "area %.17g want %.17g", area, want);
  T_CHECK(wrong == 0, "%d elements with the pressure towards the mid-plane", wrong);
  int dup;
  td_edge *open = NULL;
  int no = td_open_edges(&d, NULL, &dup, &open);
  int offsym = 0;
  for (int i = 0; i < no; i++) { /* quarter: open edges lie on the symmetry planes only */
    const double *p = td_x(&d, open[i].a), *q = td_x(&d, open[i].b);
    offsym += !((fabs(p[0]) < tol && fabs(q[0]) < tol) || (fabs(p[1]) < tol && fabs(q[1]) < tol));
  }
  free(open);
  T_CHECK(dup == 0 && (quarter ? no == 4 * m && offsym == 0 : no == 0), "%d open edges (%d off symmetry), %d doubled",
          no, offsym, dup);
  td_set *c = td_find_set(&d, "CENTER", 0);
  T_CHECK(c && c->n == 1, "CENTER");
  if (c && c->n == 1) {
    const double *x = td_x(&d, c->ids[0]);
    int ontop = 0;
    for (int e = 0; e < d.nel; e++)
      if (!strcasecmp(d.el[e].elset, "TOP"))
        for (int a = 0; a < 4; a++) ontop |= d.el[e].n[a] == c->ids[0];
    int onbot = 0;
    for (int e = 0; e < d.nel; e++)
      if (!strcasecmp(d.el[e].elset, "BOTTOM"))
        for (int a = 0; a < 4; a++) onbot |= d.el[e].n[a] == c->ids[0];
    T_CHECK(fabs(x[0]) < tol && fabs(x[1]) < tol && ontop && !onbot, "CENTER is not the top centre node");
  }
  if (quarter) {
    td_set *sx = td_find_set(&d, "SYMX", 0), *sy = td_find_set(&d, "SYMY", 0), *ed = td_find_set(&d, "EDGE", 0);
    T_CHECK(sx && sy && ed, "symmetry sets");
    if (sx && sy && ed) {
      int bad = 0;
      for (int i = 0; i < sx->n; i++) bad += fabs(td_x(&d, sx->ids[i])[0]) > tol;
      for (int i = 0; i < sy->n; i++) bad += fabs(td_x(&d, sy->ids[i])[1]) > tol;
      for (int i = 0; i < ed->n; i++) {
        const double *x = td_x(&d, ed->ids[i]);
        bad += fabs(x[0] - L / 2) > tol && fabs(x[1] - L / 2) > tol;
      }
      T_CHECK(bad == 0 && sx->n == 2 * m + 1 && sy->n == 2 * m + 1 && ed->n == 2 * m + 1, "symmetry sets wrong (%d)", bad);
    }
    T_CHECK(td_has_data_line(&d, "BOUNDARY", "SYMX, 1, 1") && td_has_data_line(&d, "BOUNDARY", "SYMY, 2, 2") &&
                td_has_data_line(&d, "BOUNDARY", "EDGE, 3, 3"), "symmetry boundary lines");
  } else {
    char lines[16][128];
    int nl = td_data_lines(&d, "BOUNDARY", lines, 16), nc = 0, dof[16];
    long long node[16];
    for (int i = 0; i < nl; i++) {
      long long id;
      int a, b;
      if (sscanf(lines[i], "%lld , %d , %d", &id, &a, &b) == 3)
        for (int k = a; k <= b; k++) { node[nc] = id; dof[nc++] = k; }
    }
    T_CHECK(nc == 6 && td_rigid_rank(&d, node, dof, nc) == 6, "full bag: %d constraints", nc);
  }
  T_CHECK(td_keyword(&d, "NO COMPRESSION", 0) != NULL, "wrinkling on");
  double E = td_data_num(&d, "ELASTIC", 0), nu = td_data_num(&d, "ELASTIC", 1);
  T_CHECK(E == 5.88e8 && nu == 0.4 && td_data_num(&d, "MEMBRANE SECTION", 0) == 6e-4, "material");
  T_CHECK(td_has_data_line(&d, "DLOAD", "BAG, P, 5000"), "pressure");
  td_free(&d);
}

int main(void)
{
  check_bag(1, 10, 0, NULL);
  check_bag(1, 3, ARGS("--n", "3"));
  check_bag(0, 10, ARGS("--quarter", "0"));
  check_bag(0, 3, ARGS("--quarter", "0", "--n", "3"));
  td_deck d;
  T_CHECK(td_gen(&d, "airbag-classic", ARGS("--static", "1")) == 0, "%s", ps_errmsg());
  T_CHECK(td_keyword(&d, "STATIC", 0) && !td_keyword(&d, "DYNAMIC", 0) && !td_keyword(&d, "DAMPING", 0), "static");
  double s0 = td_data_num(&d, "INITIAL CONDITIONS", 1);
  T_CHECK(s0 > 0 && s0 < 1e-2 * 5000 * 0.8485 / (4 * 6e-4), "static prestress %g", s0);
  td_free(&d);
  /* the heading comment states the deck's own values (it once printed the diagonal as nu
   * and the side as p: one format buffer used twice in one fprintf) */
  T_CHECK(td_gen(&d, "airbag-classic", ARGS("--diagonal", "2", "--thickness", "0.001", "--E", "7e8", "--nu", "0.35",
                                            "--pressure", "1234", "--wrinkle", "0")) == 0, "%s", ps_errmsg());
  T_CHECK(strstr(d.text, "** diagonal 2 m (side 1.414213562373095 m), t = 0.001 m, E = 700000000 Pa, nu = 0.35, "
                         "p = 1234 Pa, wrinkling off.\n") != NULL,
          "heading: %.200s", strstr(d.text, "** diagonal") ? strstr(d.text, "** diagonal") : "(none)");
  td_free(&d);
  T_CHECK(td_gen(&d, "airbag-classic", 0, NULL) == 0, "%s", ps_errmsg());
  T_CHECK(td_keyword(&d, "DYNAMIC", 0) && td_keyword(&d, "DAMPING", 0) && !td_keyword(&d, "INITIAL CONDITIONS", 0),
          "dynamic relaxation default");
  td_free(&d);
  return t_fail ? 1 : 0;
}

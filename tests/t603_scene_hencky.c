/* t603_scene_hencky.c: the Hencky disc decks (M3D3, M3D4, M3D9): element counts, every element
 * positively oriented (normal +z), the mesh tiles the rim polygon exactly (no gap, no overlap,
 * open edges only on the rim), rim nodes at radius a and fixed in dofs 1-3, CENTER at the origin,
 * a static step, and a prestress small against the Hencky stress. */
#include "t600_scenetest.h"

#define SCENE_PI_T 3.14159265358979323846
#define ARGS(...) (int)(sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

static void check_disc(const char *type, int n, int rings, double a, int argc, char **argv)
{
  td_deck d;
  int rc = td_gen(&d, "hencky", argc, argv);
  T_CHECK(rc == 0, "gen hencky: %s", ps_errmsg());
  if (rc) return;
  int r = !strcmp(type, "M3D9") ? 2 : 1, M = n * r, NR = rings * r;
  int cells = n * n + 4 * n * rings, want = !strcmp(type, "M3D3") ? 2 * cells : cells;
  T_CHECK(td_count_type(&d, type) == want && d.nel == want, "%s n=%d: %d elements, want %d", type, n, d.nel, want);
  T_CHECK(d.nnode == (long long)(M + 1) * (M + 1) + 4LL * M * NR, "%s: %lld nodes", type, d.nnode);
  /* orientation and tiling */
  double area = 0;
  int neg = 0;
  for (int e = 0; e < d.nel; e++) {
    double av[3];
    td_area_vector(&d, &d.el[e], av);
    neg += !(av[2] > 0) || fabs(av[0]) + fabs(av[1]) != 0;
    area += av[2];
  }
  int P = 4 * M; /* rim vertices */
  double poly = 0.5 * P * a * a * sin(2 * SCENE_PI_T / P);
  T_CHECK(neg == 0, "%s: %d elements not oriented +z", type, neg);
  T_CHECK(fabs(area - poly) < 1e-12 * poly, "%s: area %.17g, rim polygon %.17g", type, area, poly);
  /* open edges = the rim; RIM = the nodes at radius a */
  int dup;
  td_edge *open = NULL;
  int no = td_open_edges(&d, NULL, &dup, &open);
  T_CHECK(dup == 0 && no == P, "%s: %d open edges (want %d), %d doubled", type, no, P, dup);
  int off = 0;
  for (int i = 0; i < no; i++) {
    const double *p = td_x(&d, open[i].a), *q = td_x(&d, open[i].b);
    off += fabs(hypot(p[0], p[1]) - a) > 1e-12 * a || fabs(hypot(q[0], q[1]) - a) > 1e-12 * a;
  }
  free(open);
  T_CHECK(off == 0, "%s: %d open edges off the rim", type, off);
  td_set *rim = td_find_set(&d, "RIM", 0);
  T_CHECK(rim && rim->n == P, "%s: RIM has %d nodes", type, rim ? rim->n : -1);
  int rimbad = 0, onrim = 0;
  if (rim)
    for (int i = 0; i < rim->n; i++) {
      const double *x = td_x(&d, rim->ids[i]);
      rimbad += fabs(hypot(x[0], x[1]) - a) > 1e-12 * a || x[2] != 0;
    }
  for (long long id = 1; id <= d.maxid; id++) {
    if (!d.has[id]) continue;
    const double *x = td_x(&d, id);
    double rr = hypot(x[0], x[1]);
    onrim += fabs(rr - a) <= 1e-12 * a;
    rimbad += rr > a * (1 + 1e-12);
  }
  T_CHECK(rimbad == 0 && onrim == P, "%s: %d rim nodes off the circle, %d nodes on it", type, rimbad, onrim);
  T_CHECK(td_has_data_line(&d, "BOUNDARY", "RIM, 1, 3"), "%s: rim not fixed", type);
  td_set *c = td_find_set(&d, "CENTER", 0);
  T_CHECK(c && c->n == 1 && td_x(&d, c->ids[0])[0] == 0 && td_x(&d, c->ids[0])[1] == 0, "%s: CENTER", type);
  T_CHECK(td_keyword(&d, "STATIC", 0) && !td_keyword(&d, "DYNAMIC", 0), "%s: static step", type);
  T_CHECK(td_keyword(&d, "NO COMPRESSION", 0) == NULL, "%s: Hencky is pure SVK, no wrinkling", type);
  td_free(&d);
}

int main(void)
{
  check_disc("M3D4", 16, 8, 0.1, 0, NULL);
  check_disc("M3D3", 6, 3, 0.1, ARGS("--type", "M3D3", "--n", "6"));
  check_disc("M3D9", 6, 4, 0.1, ARGS("--type", "M3D9", "--n", "6", "--rings", "4"));
  check_disc("M3D4", 2, 1, 2.5, ARGS("--n", "2", "--radius", "2.5"));
  check_disc("M3D9", 32, 16, 0.1, ARGS("--type", "M3D9", "--n", "32"));

  /* load, prestress, first increment */
  td_deck d;
  T_CHECK(td_gen(&d, "hencky", 0, NULL) == 0, "%s", ps_errmsg());
  double E = td_data_num(&d, "ELASTIC", 0), nu = td_data_num(&d, "ELASTIC", 1), t = td_data_num(&d, "MEMBRANE SECTION", 0);
  char lines[4][128];
  double p = 0;
  T_CHECK(td_data_lines(&d, "DLOAD", lines, 4) == 1 && sscanf(lines[0], "DISC, P, %lf", &p) == 1, "DLOAD");
  double q = p * 0.1 / (E * t);
  T_CHECK(nu == 0.3 && q >= 1e-5 && q <= 1e-3, "nu %g, p a/(E t) = %g", nu, q);
  double s0 = td_data_num(&d, "INITIAL CONDITIONS", 1), sH = 0.4311 * E * cbrt(q * q);
  T_CHECK(s0 > 0 && s0 <= 2e-3 * sH, "prestress %g against Hencky centre stress %g", s0, sH);
  double inc = td_data_num(&d, "STATIC", 0);
  T_CHECK(inc > 0 && inc <= 0.1 && td_data_num(&d, "STATIC", 1) == 1, "increment %g", inc);
  td_free(&d);
  T_CHECK(td_gen(&d, "hencky", ARGS("--prestress", "0", "--inc", "0.25")) == 0, "%s", ps_errmsg());
  T_CHECK(td_keyword(&d, "INITIAL CONDITIONS", 0) == NULL && td_data_num(&d, "STATIC", 0) == 0.25, "overrides");
  td_free(&d);
  return t_fail ? 1 : 0;
}

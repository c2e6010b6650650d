/* t605_scene_g12.c: the G12-like parachute: counts close to the study's (2182 M3D9, 3037 T3D2,
 * 9 MASS, 9633 nodes), deck order membranes -> cables -> masses, the counts in the header comment
 * equal the real ones, canopy flat at z = h with normals -z (pressure lifts it), skirt radius and
 * line lengths, the payload weight, and the held / free set-ups. */
#include "t600_scenetest.h"

#define ARGS(...) (int)(sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

static int rank_of(const char *t) { return !strcmp(t, "M3D9") ? 0 : !strcmp(t, "T3D2") ? 1 : !strcmp(t, "MASS") ? 2 : 9; }

int main(void)
{
  td_deck d;
  T_CHECK(td_gen(&d, "g12", 0, NULL) == 0, "%s", ps_errmsg());
  int nm = td_count_type(&d, "M3D9"), nc = td_count_type(&d, "T3D2"), nk = td_count_type(&d, "MASS");
  T_CHECK(fabs(nm / 2182.0 - 1) < 0.01, "%d M3D9", nm);
  T_CHECK(fabs(nc / 3037.0 - 1) < 0.02, "%d T3D2", nc);
  T_CHECK(nk == 9 && nm + nc + nk == d.nel, "%d MASS of %d", nk, d.nel);
  T_CHECK(fabs(d.nnode / 9633.0 - 1) < 0.02, "%lld nodes", d.nnode);
  int order = 0;
  for (int e = 1; e < d.nel; e++) order += rank_of(d.el[e].type) < rank_of(d.el[e - 1].type) || d.el[e].id != e + 1;
  T_CHECK(order == 0 && rank_of(d.el[0].type) == 0, "elements not in the order membranes, cables, masses");
  char want[256];
  snprintf(want, sizeof want, "** counts: %d M3D9 membranes, %d T3D2 cables", nm, nc);
  T_CHECK(strstr(d.text, want) != NULL, "header lacks '%s'", want);
  snprintf(want, sizeof want, "9 MASS,\n** %lld nodes, %lld equations", d.nnode, 3 * d.nnode);
  T_CHECK(strstr(d.text, want) != NULL, "header lacks the node count");
  /* canopy: flat at z = h, normals -z, skirt at radius R */
  const double R = 9.7536, Ll = 15.60576, h = sqrt(Ll * Ll - R * R);
  double area = 0;
  int wrong = 0;
  for (int e = 0; e < d.nel; e++) {
    if (strcmp(d.el[e].type, "M3D9")) continue;
    double av[3];
    td_area_vector(&d, &d.el[e], av);
    wrong += !(av[2] < 0);
    area -= av[2];
    for (int a = 0; a < 9; a++) wrong += td_x(&d, d.el[e].n[a])[2] != h;
  }
  T_CHECK(wrong == 0, "%d canopy elements off z = h or not normal -z", wrong);
  double disc = 3.14159265358979323846 * (R * R - 0.25);
  T_CHECK(area < disc && area > 0.995 * disc, "canopy area %g vs annulus %g", area, disc);
  int dup;
  int open = td_open_edges(&d, "CANOPY", &dup, NULL);
  T_CHECK(dup == 0 && open == 2 * 2 * 2 * 64, "canopy: %d open edges (vent + skirt), %d doubled", open, dup);
  /* lines: 64 chains from the skirt to the confluence, each of length L */
  td_set *lines = td_find_set(&d, "LINES", 1), *conf = td_find_set(&d, "CONFLUENCE", 0);
  T_CHECK(lines && conf && conf->n == 1, "LINES / CONFLUENCE sets");
  if (lines && conf) {
    const double *c = td_x(&d, conf->ids[0]);
    T_CHECK(c[0] == 0 && c[1] == 0 && c[2] == 0, "confluence at the origin");
    int ends = 0, bad = 0;
    double total = 0;
    for (int i = 0; i < lines->n; i++) {
      const td_elem *e = &d.el[lines->ids[i] - 1];
      const double *a = td_x(&d, e->n[0]), *b = td_x(&d, e->n[1]);
      total += sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      ends += e->n[1] == conf->ids[0];
      if (a[2] == h) bad += fabs(hypot(a[0], a[1]) - R) > 1e-9;
    }
    T_CHECK(ends == 64 && bad == 0, "%d lines reach the confluence, %d start off the skirt", ends, bad);
    T_CHECK(fabs(total - 64 * Ll) < 1e-9 * 64 * Ll, "total line length %.15g", total);
  }
  /* payload: 9 masses summing to 9785.6 N / g */
  double mass = td_data_num(&d, "MASS", 0), g = 9.81;
  T_CHECK(fabs(9 * mass * g - 9785.6) < 1e-9 * 9785.6, "payload weight %.15g", 9 * mass * g);
  T_CHECK(td_has_data_line(&d, "BOUNDARY", "CONFLUENCE, 1, 3"), "held confluence by default");
  T_CHECK(td_has_data_line(&d, "DLOAD", "PAYLOAD, GRAV, 9.81, 0, 0, -1") && td_has_data_line(&d, "DLOAD", "LINES, DRAG, 0.05, 0, 0, 8.5"),
          "gravity and drag lines");
  T_CHECK(td_keyword(&d, "AMPLITUDE", 0) && td_keyword(&d, "NO COMPRESSION", 0), "ramp and wrinkling");
  T_CHECK(td_data_num(&d, "DYNAMIC", 0) == 1e-3 && fabs(td_data_num(&d, "DYNAMIC", 1) - 6) < 1e-12, "6000 x 1e-3 s");
  td_free(&d);

  T_CHECK(td_gen(&d, "g12", ARGS("--hold", "0", "--gores", "12", "--across", "1", "--radial", "4", "--line-elements", "3")) == 0,
          "%s", ps_errmsg());
  T_CHECK(td_count_type(&d, "M3D9") == 48 && td_count_type(&d, "T3D2") == 12 * 8 + 24 + 36, "small counts");
  T_CHECK(!td_keyword(&d, "BOUNDARY", 0) && td_has_data_line(&d, "DLOAD", "LINES, DRAG, 1, 0, 0, 0"), "free descent");
  td_free(&d);
  return t_fail ? 1 : 0;
}

/* t602_scene_catenary.c: the hanging-chain deck: 20 T3D2 of exactly L/n, polyline length 12 m,
 * pinned supports 10 m apart, the reference shape in equilibrium as an inextensible chain,
 * rho A g = 10 N/m, EA = 1e5 N; and the settled tensions the deck's header states
 * (SVK 46.81883 N, Hooke 46.81875 N) recomputed here from the discrete equilibrium. */
#include "t600_scenetest.h"

#define ARGS(...) (int)(sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

/* Span of the discrete extensible chain for horizontal tension H; law 0 Hooke, 1 SVK. */
static double chain_span(double H, int n, double L, double w, double EA, int law)
{
  double le = L / n, W = w * le, s = 0;
  for (int i = 0; i < n; i++) {
    double V = W * (0.5 * (n - 1) - i), T = sqrt(H * H + V * V), lam;
    if (law == 0) lam = 1 + T / EA;
    else { /* lam EA (lam^2 - 1)/2 = T */
      lam = 1 + T / EA;
      for (int it = 0; it < 50; it++) {
        double f = lam * EA * (lam * lam - 1) / 2 - T, df = EA * (3 * lam * lam - 1) / 2;
        lam -= f / df;
      }
    }
    s += le * lam * H / T;
  }
  return s;
}

static double chain_H(int n, double L, double S, double w, double EA, int law)
{
  double lo = 1e-6, hi = 1e6;
  for (int it = 0; it < 200; it++) {
    double m = 0.5 * (lo + hi);
    if (chain_span(m, n, L, w, EA, law) < S) lo = m; else hi = m;
  }
  return 0.5 * (lo + hi);
}

static void check_chain(int n, double S, double L, int argc, char **argv)
{
  td_deck d;
  int rc = td_gen(&d, "catenary", argc, argv);
  T_CHECK(rc == 0, "gen catenary: %s", ps_errmsg());
  if (rc) return;
  T_CHECK(td_count_type(&d, "T3D2") == n && d.nel == n && d.nnode == n + 1, "n=%d: %d elements %lld nodes", n,
          d.nel, d.nnode);
  double len = 0, maxdev = 0, le = L / n;
  for (int e = 0; e < d.nel; e++) {
    const double *a = td_x(&d, d.el[e].n[0]), *b = td_x(&d, d.el[e].n[1]);
    double l = sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    len += l;
    if (fabs(l - le) > maxdev) maxdev = fabs(l - le);
    T_CHECK(d.el[e].n[0] == e + 1 && d.el[e].n[1] == e + 2, "element %d is not a chain link", e + 1);
  }
  T_CHECK(fabs(len - L) < 1e-9, "n=%d: polyline length %.17g, want %g", n, len, L);
  T_CHECK(maxdev < 1e-12, "n=%d: a segment differs from L/n by %g", n, maxdev);
  const double *x1 = td_x(&d, 1), *xn = td_x(&d, n + 1);
  T_CHECK(x1[0] == 0 && x1[1] == 0 && x1[2] == 0 && xn[0] == S && xn[1] == 0 && xn[2] == 0, "supports");
  /* the sag hangs below, symmetric */
  int bad = 0;
  for (int i = 2; i <= n; i++) {
    const double *x = td_x(&d, i), *m = td_x(&d, n + 2 - i);
    bad += !(x[2] < 0) || x[1] != 0 || fabs(x[2] - m[2]) > 1e-12 || fabs(x[0] + m[0] - S) > 1e-12;
  }
  T_CHECK(bad == 0, "n=%d: %d nodes not sagging symmetrically below the supports", n, bad);
  /* inextensible equilibrium: the horizontal component of the link direction times the tension
   * V_i/sin is the same in every link (lumped weight w L/n per interior node) */
  double W = 10.0 * le, H0 = -1;
  for (int e = 0; e < n; e++) {
    double V = W * (0.5 * (n - 1) - e);
    const double *a = td_x(&d, e + 1), *b = td_x(&d, e + 2);
    double dx = b[0] - a[0], dz = b[2] - a[2];
    if (fabs(V) < 1e-9) continue;
    double H = V * dx / (-dz);
    if (H0 < 0) H0 = H;
    T_CHECK(fabs(H - H0) < 1e-9 * H0, "link %d: H %.15g vs %.15g", e + 1, H, H0);
  }
  /* supports pinned, interior held in y */
  T_CHECK(td_has_data_line(&d, "BOUNDARY", "SUPPORTS, 1, 3") && td_has_data_line(&d, "BOUNDARY", "INTERIOR, 2, 2"),
          "boundary lines");
  td_set *sup = td_find_set(&d, "SUPPORTS", 0), *in = td_find_set(&d, "INTERIOR", 0);
  T_CHECK(sup && sup->n == 2 && sup->ids[0] == 1 && sup->ids[1] == n + 1, "SUPPORTS");
  T_CHECK(in && in->n == n - 1, "INTERIOR");
  T_CHECK(td_find_set(&d, "MID", 0) != NULL, "MID");
  td_free(&d);
}

int main(void)
{
  check_chain(20, 10, 12, 0, NULL);
  check_chain(7, 10, 12, ARGS("--n", "7"));
  check_chain(40, 3, 5, ARGS("--n", "40", "--span", "3", "--length", "5"));

  td_deck d;
  T_CHECK(td_gen(&d, "catenary", 0, NULL) == 0, "%s", ps_errmsg());
  double E = td_data_num(&d, "ELASTIC", 0), rho = td_data_num(&d, "DENSITY", 0), A = td_data_num(&d, "SOLID SECTION", 0);
  T_CHECK(fabs(E * A - 1e5) < 1e-9 * 1e5, "EA = %.17g", E * A);
  T_CHECK(fabs(rho * A * 9.81 - 10) < 1e-12 * 10, "rho A g = %.17g", rho * A * 9.81);
  T_CHECK(td_has_data_line(&d, "DLOAD", "CHAIN, GRAV, 9.81, 0, 0, -1"), "gravity line");
  T_CHECK(td_keyword(&d, "NO COMPRESSION", 0) && td_keyword(&d, "DAMPING", 0), "tension-only, damped");
  T_CHECK(td_keyword(&d, "NODE PRINT", 0) && strstr(td_keyword(&d, "NODE PRINT", 0)->line, "NSET=CHAIN"), "print");
  td_free(&d);

  /* the stated answers */
  double Hs = chain_H(20, 12, 10, 10, 1e5, 1), Hh = chain_H(20, 12, 10, 10, 1e5, 0);
  T_CHECK(fabs(Hs - 46.81883) < 5e-6, "SVK H %.10g", Hs);
  T_CHECK(fabs(Hh - 46.81875) < 5e-6, "Hooke H %.10g", Hh);
  T_CHECK(fabs(Hs / 46.852985 - 1) < 1e-3, "within 0.1%% of Irvine");
  return t_fail ? 1 : 0;
}

/* NP: 1 2 3 */
/* t434_enclosure: the closed pressure-loaded surfaces of a model and their enclosed volumes
 * (enclosure.h), summed over the ranks' elements:
 *  - a cube [-1,1]^3 of six M3D4 and of six M3D9, and an octahedron of eight M3D3, outward node
 *    order: one closed surface, V0 = -8 (-4/3: the pressure's sign, normals out), area 24
 *    (4 sqrt 3); every element reversed: +8; at a non-affine displacement the volume equals
 *    the volume integral of det J over the trilinear (M3D4) or triquadratic (M3D9) hexahedron
 *    whose faces they are, and the octahedron's d1.(d2 x d3)/6 (its diagonals), to 1e-12, also
 *    with the model 2300 away from the origin; mirrored, the surface is turned inside out (enclosure_inside_out says so);
 *  - one face left unloaded, or one face reversed: no closed surface;
 *  - the flat start of gen airbag (50 x 50, two coincident sheets): one closed surface of
 *    5000 elements, V0 = 0, oriented by the pressure (+1; -1 with BAG, P negated), inflated by
 *    it; a collapsed area is absurd only where the pressure inflates. */
#include "lib/amg_util.h"
#include "lib/run_util.h"
#include "enclosure.h"
#include "hht.h"

enum { CUBE4, CUBE9, OCTA };

static int rank_, nranks_;
static real offset_;   /* the decks' nodes are shifted by (1, -2, 0.5) offset_ */
static const real dir_[3] = {1, -2, 0.5};

/* node id of grid point (i, j, k) in {0,1,2}^3 of the cube [-1,1]^3 */
static int gid(int i, int j, int k) { return 1 + i + 3 * j + 9 * k; }

/* The deck of one closed surface (kind), node order outward; flip: every element reversed;
 * skip: element skip (1-based) left out of the loaded set; rev1: element 1 alone reversed;
 * p: the pressure. */
static char *surface_deck(int kind, int flip, int skip, int rev1, double p, size_t *len)
{
  size_t cap = 16384, k = 0;
  char *b = malloc(cap);
  k += snprintf(b + k, cap - k, "*HEADING\nenclosure test\n*NODE, NSET=ALL\n");
  int conn[8][9], nel = 0, nn = 0;
  if (kind == OCTA) {
    const double v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int a = 0; a < 6; a++)
      k += snprintf(b + k, cap - k, "%d, %.17g, %.17g, %.17g\n", a + 1, v[a][0] + offset_ * dir_[0],
                    v[a][1] + offset_ * dir_[1], v[a][2] + offset_ * dir_[2]);
    for (int sx = 0; sx < 2; sx++)
      for (int sy = 0; sy < 2; sy++)
        for (int sz = 0; sz < 2; sz++) {
          int c[3] = {1 + sx, 3 + sy, 5 + sz};
          if ((sx + sy + sz) % 2) { int t = c[1]; c[1] = c[2]; c[2] = t; }   /* (x, y, z) is outward for + + + */
          for (int a = 0; a < 3; a++) conn[nel][a] = c[a];
          nel++;
        }
    nn = 3;
  } else {
    for (int kk = 0; kk < 3; kk++)
      for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++) {
          if (i == 1 && j == 1 && kk == 1) continue;   /* the body's centre is no face node */
          if (kind == CUBE4 && (i == 1 || j == 1 || kk == 1)) continue;
          k += snprintf(b + k, cap - k, "%d, %.17g, %.17g, %.17g\n", gid(i, j, kk), i - 1 + offset_ * dir_[0],
                        j - 1 + offset_ * dir_[1], kk - 1 + offset_ * dir_[2]);
        }
    /* face of axis a at side s: parametric (xi, eta) along axes (b, c) with e_b x e_c = +-e_a */
    for (int a = 0; a < 3; a++)
      for (int s = 0; s < 3; s += 2) {
        int ab = (a + 1) % 3, ac = (a + 2) % 3;
        if (s == 0) { int t = ab; ab = ac; ac = t; }
        const int pq[9][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}, {2, 1}, {1, 2}, {0, 1}, {1, 1}};
        for (int q = 0; q < 9; q++) {
          int ijk[3];
          ijk[a] = s; ijk[ab] = pq[q][0]; ijk[ac] = pq[q][1];
          conn[nel][q] = gid(ijk[0], ijk[1], ijk[2]);
        }
        nel++;
      }
    nn = kind == CUBE4 ? 4 : 9;
  }
  const char *type = kind == OCTA ? "M3D3" : kind == CUBE4 ? "M3D4" : "M3D9";
  k += snprintf(b + k, cap - k, "*ELEMENT, TYPE=%s, ELSET=SKIN\n", type);
  const int nc = kind == OCTA ? 3 : 4;
  for (int e = 0; e < nel; e++) {
    int c[9];
    for (int q = 0; q < nn; q++) c[q] = conn[e][q];
    if (flip || (rev1 && e == 0)) {   /* reversed: corners 1, nc, ..., 2; the mid-sides follow their edges */
      for (int q = 1; q < nc; q++) c[q] = conn[e][nc - q];
      if (nn == 9) { c[4] = conn[e][7]; c[5] = conn[e][6]; c[6] = conn[e][5]; c[7] = conn[e][4]; }
    }
    k += snprintf(b + k, cap - k, "%d", e + 1);
    for (int q = 0; q < nn; q++) k += snprintf(b + k, cap - k, ", %d", c[q]);
    k += snprintf(b + k, cap - k, "\n");
  }
  k += snprintf(b + k, cap - k, "*ELSET, ELSET=LOADED\n");
  for (int e = 1; e <= nel; e++) if (e != skip) k += snprintf(b + k, cap - k, "%d\n", e);
  k += snprintf(b + k, cap - k, "*MATERIAL, NAME=F\n*ELASTIC\n1e6, 0.3\n*DENSITY\n1\n"
                                "*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=F\n0.001\n"
                                "*BOUNDARY\nALL, 1, 3\n*STEP\n*STATIC\n1, 1\n*DLOAD\nLOADED, P, %g\n*END STEP\n", p);
  *len = k;
  return b;
}

/* the test's motion of the unshifted reference Y: a smooth non-affine map, mirrored in x */
static void phi0(const real *Y, int mirror, real *x)
{
  x[0] = Y[0] + 0.1 * Y[1] * Y[2] + 0.05 * Y[0] * Y[0];
  x[1] = Y[1] + 0.2 * Y[0] * Y[2] - 0.07 * Y[2] * Y[2];
  x[2] = 1.3 * Y[2] + 0.15 * Y[0] * Y[1] + 0.04 * Y[1] * Y[1];
  if (mirror) x[0] = -x[0];
}

/* the same about the shifted deck's reference X */
static void phi(const real *X, int mirror, real *x)
{
  real Y[3];
  for (int i = 0; i < 3; i++) Y[i] = X[i] - offset_ * dir_[i];
  phi0(Y, mirror, x);
  for (int i = 0; i < 3; i++) x[i] += offset_ * dir_[i];
}

/* The exact volume of the hexahedron whose trilinear (q = 2 points per axis) or
 * triquadratic (q = 3) interpolation of phi bounds the cube's faces: sum of det J over a
 * 3 x 3 x 3 Gauss rule (exact for det J's degree 5 per axis). */
static real hex_volume(int q)
{
  const real gp[3] = {-sqrt(0.6), 0, sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  real node[3][3][3][3];
  for (int i = 0; i < q; i++)
    for (int j = 0; j < q; j++)
      for (int k = 0; k < q; k++) {
        const real X[3] = {q == 2 ? 2.0 * i - 1 : i - 1.0, q == 2 ? 2.0 * j - 1 : j - 1.0, q == 2 ? 2.0 * k - 1 : k - 1.0};
        phi0(X, 0, node[i][j][k]);
      }
  real V = 0;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      for (int c = 0; c < 3; c++) {
        const real t[3] = {gp[a], gp[b], gp[c]};
        real N[3][3], dN[3][3];   /* per axis: 1-D shape functions and their derivatives */
        for (int d = 0; d < 3; d++) {
          const real s = t[d];
          if (q == 2) { N[d][0] = (1 - s) / 2; N[d][1] = (1 + s) / 2; dN[d][0] = -0.5; dN[d][1] = 0.5; }
          else {
            N[d][0] = s * (s - 1) / 2; N[d][1] = 1 - s * s; N[d][2] = s * (s + 1) / 2;
            dN[d][0] = s - 0.5; dN[d][1] = -2 * s; dN[d][2] = s + 0.5;
          }
        }
        real J[3][3] = {{0}};
        for (int i = 0; i < q; i++)
          for (int j = 0; j < q; j++)
            for (int k = 0; k < q; k++) {
              const real g[3] = {dN[0][i] * N[1][j] * N[2][k], N[0][i] * dN[1][j] * N[2][k], N[0][i] * N[1][j] * dN[2][k]};
              for (int r = 0; r < 3; r++)
                for (int s = 0; s < 3; s++) J[r][s] += node[i][j][k][r] * g[s];
            }
        const real det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        V += gw[a] * gw[b] * gw[c] * det;
      }
  return V;
}

/* The model of a deck, split over the ranks in element blocks. */
static decomp *split(const char *deck, size_t len, model *m)
{
  if (deck_read_buffer("enclosure.inp", deck, len, m)) FAIL("deck: %s", ps_errmsg());
  int *part = calloc((size_t)m->nelem + 1, sizeof *part), *owner = calloc((size_t)m->nnode + 1, sizeof *owner);
  for (gidx e = 0; e < m->nelem; e++) part[e] = (int)(e * nranks_ / m->nelem);
  balance_node_owners(m, part, nranks_, owner);
  decomp *d;
  if (decomp_create(MPI_COMM_WORLD, m, part, owner, &d)) FAIL("decomp: %s", ps_errmsg());
  free(part); free(owner);
  return d;
}

/* volume and area of surface 0 at the displacement phi - X (moved 0: none), all ranks */
static void volume(const enclosure *en, const decomp *d, int moved, int mirror, real *VA)
{
  real *u = calloc(3 * (size_t)d->nloc + 1, sizeof(real));
  for (lidx l = 0; moved && l < d->nloc; l++) {
    real x[3];
    phi(d->X + 3 * l, mirror, x);
    for (int i = 0; i < 3; i++) u[3 * l + i] = x[i] - d->X[3 * l + i];
  }
  VA[0] = VA[1] = 0;
  enclosure_volumes_local(en, d, u, VA);
  MPI_Allreduce(MPI_IN_PLACE, VA, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  free(u);
}

static void close_to(real got, real want, const char *what, int kind, int flip)
{
  if (!(fabs(got - want) <= 1e-12 * fmax(1, fabs(want))))
    FAIL("surface %d (flip %d, offset %g): %s %.17g, want %.17g (difference %.3g)", kind, flip, offset_, what, got, want,
         got - want);
}

static void closed_surface(int kind, int flip)
{
  size_t len;
  char *deck = surface_deck(kind, flip, 0, 0, 1.0, &len);
  model m;
  decomp *d = split(deck, len, &m);
  free(deck);
  enclosure en;
  enclosure_find(&m, HHT_INSIDE_OUT, &en);
  if (en.nsurf != 1) FAIL("surface %d (flip %d): %d closed surfaces, want 1", kind, flip, en.nsurf);
  const real sg = flip ? 1 : -1, V0 = kind == OCTA ? 4.0 / 3 : 8, A0 = kind == OCTA ? 4 * sqrt(3.0) : 24;
  close_to(en.V0[0], sg * V0, "V0", kind, flip);
  close_to(en.A0[0], A0, "A0", kind, flip);
  if (en.orient[0] != (flip ? 1 : -1)) FAIL("surface %d (flip %d): orientation %d", kind, flip, en.orient[0]);
  real VA[2];
  volume(&en, d, 0, 0, VA);
  close_to(VA[0], sg * V0, "V(u = 0)", kind, flip);
  close_to(VA[1], A0, "A(u = 0)", kind, flip);
  {
    volume(&en, d, 1, 0, VA);
    real want;
    if (kind == OCTA) {
      /* any octahedron of faces (X+-, Y+-, Z+-): the sum of its faces' tetrahedra
       * X.(Y x Z)/6 with the signs of the octants is, by the triple product's linearity,
       * d1.(d2 x d3)/6 with the diagonals d1 = X+ - X-, d2 = Y+ - Y-, d3 = Z+ - Z- */
      real x[6][3], d1[3], d2[3], d3[3];
      const real v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (int a = 0; a < 6; a++) phi0(v[a], 0, x[a]);
      for (int i = 0; i < 3; i++) { d1[i] = x[0][i] - x[1][i]; d2[i] = x[2][i] - x[3][i]; d3[i] = x[4][i] - x[5][i]; }
      want = (d1[0] * (d2[1] * d3[2] - d2[2] * d3[1]) + d1[1] * (d2[2] * d3[0] - d2[0] * d3[2]) +
              d1[2] * (d2[0] * d3[1] - d2[1] * d3[0])) / 6;
    } else
      want = hex_volume(kind == CUBE4 ? 2 : 3);
    close_to(VA[0], sg * want, "V(phi)", kind, flip);
    volume(&en, d, 1, 1, VA);
    close_to(VA[0], -sg * want, "V(mirrored phi)", kind, flip);
    char why[128] = "";
    const int io = enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why);
    if (io != 0 || !strstr(why, "turned inside out")) FAIL("surface %d (flip %d): mirrored: %d '%s'", kind, flip, io, why);
    volume(&en, d, 1, 0, VA);
    if (enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why) != -1)
      FAIL("surface %d (flip %d): inside out at phi: %s", kind, flip, why);
  }
  enclosure_free(&en);
  decomp_destroy(&d);
  model_destroy(&m);
}

static void not_closed(int kind, int skip, int rev1)
{
  size_t len;
  char *deck = surface_deck(kind, 0, skip, rev1, 1.0, &len);
  model m;
  if (deck_read_buffer("enclosure.inp", deck, len, &m)) FAIL("deck: %s", ps_errmsg());
  free(deck);
  enclosure en;
  enclosure_find(&m, HHT_INSIDE_OUT, &en);
  if (en.nsurf != 0) FAIL("surface %d, face %d unloaded, face 1 reversed %d: %d closed surfaces", kind, skip, rev1, en.nsurf);
  enclosure_free(&en);
  model_destroy(&m);
}

static void airbag(double psign)
{
  const char *path = "/tmp/t434_airbag.inp";
  if (rank_ == 0) ru_gen_scene("airbag", path);
  MPI_Barrier(MPI_COMM_WORLD);
  model m;
  if (deck_read(path, &m)) FAIL("airbag: %s", ps_errmsg());
  for (int k = 0; k < m.steps[0].ndload; k++) m.steps[0].dloads[k].value *= psign;
  enclosure en;
  enclosure_find(&m, HHT_INSIDE_OUT, &en);
  if (en.nsurf != 1) FAIL("airbag: %d closed surfaces, want 1", en.nsurf);
  gidx n = 0;
  for (gidx e = 0; e < m.nelem; e++) n += en.esurf[e] == 0;
  if (n != 5000) FAIL("airbag: the surface has %lld elements, want 5000", (long long)n);
  if (en.V0[0] != 0) FAIL("airbag: V0 = %g, want 0 (coincident sheets)", en.V0[0]);
  if (en.orient[0] != (psign > 0 ? 1 : -1) || !en.inflates[0])
    FAIL("airbag, pressure sign %g: orientation %d, inflates %d", psign, en.orient[0], en.inflates[0]);
  /* collapsed: absurd where the pressure inflates; a state at V0 with the reference area is not */
  real VA[2] = {0, en.A0[0]};
  char why[128] = "";
  if (enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why) != -1) FAIL("airbag: flat start absurd: %s", why);
  VA[1] = 0.5 * HHT_COLLAPSED * en.A0[0];
  if (enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why) != 0 || !strstr(why, "collapsed"))
    FAIL("airbag: a collapsed bag is not absurd: '%s'", why);
  en.inflates[0] = 0;
  if (enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why) != -1)
    FAIL("airbag: collapsed under a pressure that does not inflate it called absurd: %s", why);
  VA[0] = -2 * HHT_INSIDE_OUT * pow(en.A0[0], 1.5) * en.orient[0];
  if (enclosure_inside_out(&en, 0, HHT_INSIDE_OUT, HHT_COLLAPSED, VA, why, sizeof why) != 0 || !strstr(why, "inside out"))
    FAIL("airbag: sheets through each other not absurd: '%s'", why);
  enclosure_free(&en);
  model_destroy(&m);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks_);
  for (int far = 0; far < 2; far++) {
    offset_ = far ? 1e3 : 0;   /* far from the origin: the volumes are taken about the surface's centre */
    for (int kind = CUBE4; kind <= OCTA; kind++) {
      closed_surface(kind, 0);
      closed_surface(kind, 1);
      not_closed(kind, 2, 0);
      not_closed(kind, 0, 1);
    }
  }
  airbag(1);
  airbag(-1);
  MPI_Finalize();
  return 0;
}

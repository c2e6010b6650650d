/* t007_pressure_closed: uniform pressure on a closed, smoothly distorted cube surface meshed with
 * T3, Q4, Q9, T6 or Q8 (2x2 cells per face; T3, T6: two triangles per cell): zero net force, and nodal forces f = -p dV/dx where V is
 * the signed volume (1/3) int x.n da by the node-order normal (finite difference of V). With
 * inward normals V < 0, so f = +p d|V|/dx pushes outward (how an inflated bag is meshed). */
#include "lib/kernel_util.h"

#define M 2
#define NL (2 * M + 1)
#define MAXE (6 * M * M * 2)
static int nelem, conn[MAXE][9], etype;
static real xg[3 * NL * NL * NL];

static void phi(const real *P, real *x)
{
  x[0] = P[0] + 0.15 * sin(1.3 * P[1] + 0.4 * P[2]) + 0.05 * P[0] * P[1];
  x[1] = P[1] + 0.12 * cos(0.7 * P[2] + P[0]) - 0.1 * P[2] * P[2];
  x[2] = P[2] + 0.1 * sin(P[0] + 2 * P[1]);
}

static void build(int type, int inward)
{
  static const real fn[6][3][3] = { /* centre, a, b with a x b outward */
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  real xi[9], eta[9];
  node_params(type == ELEM_M3D3 ? ELEM_M3D4 : type == ELEM_M3D6 ? ELEM_M3D9 : type, xi, eta);
  etype = type; nelem = 0;
  for (int f = 0; f < 6; f++)
    for (int i = 0; i < M; i++)
      for (int j = 0; j < M; j++) {
        const real *c = fn[f][0], *a = fn[f][inward ? 2 : 1], *b = fn[f][inward ? 1 : 2];
        int nodes[9];
        const int nn = type == ELEM_M3D3 ? 4 : type == ELEM_M3D6 ? 9 : kernel_nnode(type);
        for (int k = 0; k < nn; k++) {
          const real s = -1 + (2 * i + 1 + xi[k]) / M, t = -1 + (2 * j + 1 + eta[k]) / M;
          real P[3];
          int key = 0;
          for (int d = 0; d < 3; d++) { P[d] = c[d] + s * a[d] + t * b[d]; key = key * NL + (int)lround((P[d] + 1) * M); }
          phi(P, xg + 3 * key);
          nodes[k] = key;
        }
        if (type == ELEM_M3D3) {
          conn[nelem][0] = nodes[0]; conn[nelem][1] = nodes[1]; conn[nelem][2] = nodes[2]; nelem++;
          conn[nelem][0] = nodes[0]; conn[nelem][1] = nodes[2]; conn[nelem][2] = nodes[3]; nelem++;
        } else if (type == ELEM_M3D6) { /* the cell's Q9 nodes: corners, mid-sides, centre */
          static const int t6[2][6] = {{0, 1, 2, 4, 5, 8}, {0, 2, 3, 8, 6, 7}};
          for (int h = 0; h < 2; h++, nelem++)
            for (int k = 0; k < 6; k++) conn[nelem][k] = nodes[t6[h][k]];
        } else {
          memcpy(conn[nelem], nodes, sizeof nodes); nelem++;
        }
      }
}

static void gather(int e, const real *x, real *Xe)
{
  for (int a = 0; a < kernel_nnode(etype); a++) for (int i = 0; i < 3; i++) Xe[3 * a + i] = x[3 * conn[e][a] + i];
}

static real volume(const real *x)
{
  const kernel_rule *R = kernel_rule_of(etype, 0);
  const int nn = R->nn;
  real V = 0, Xe[27];
  for (int e = 0; e < nelem; e++) {
    gather(e, x, Xe);
    for (int g = 0; g < R->ng; g++) {
      real p[3] = {0, 0, 0}, a1[3] = {0, 0, 0}, a2[3] = {0, 0, 0};
      for (int a = 0; a < nn; a++) for (int i = 0; i < 3; i++) {
        p[i] += R->N[g * nn + a] * Xe[3 * a + i];
        a1[i] += R->dNxi[g * nn + a] * Xe[3 * a + i]; a2[i] += R->dNeta[g * nn + a] * Xe[3 * a + i];
      }
      const real n[3] = {a1[1] * a2[2] - a1[2] * a2[1], a1[2] * a2[0] - a1[0] * a2[2], a1[0] * a2[1] - a1[1] * a2[0]};
      V += R->w[g] * (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / 3;
    }
  }
  return V;
}

int main(void)
{
  const int *types = memb_types;
  const int used_n = NL * NL * NL;
  for (int it = 0; it < ELEM_NMEMB; it++)
    for (int inward = 0; inward < 2; inward++) {
      const int type = types[it], nn = kernel_nnode(type);
      memset(xg, 0, sizeof xg);
      build(type, inward);
      const real p = 23.94;
      static real fg[3 * NL * NL * NL], Xe[27], ue[27], fe[27];
      memset(fg, 0, sizeof fg); memset(ue, 0, sizeof ue);
      for (int e = 0; e < nelem; e++) {
        gather(e, xg, Xe);
        EXPECT(pressure_force_elem(type, Xe, ue, p, fe, NULL) == KERN_OK, "rc");
        for (int a = 0; a < nn; a++) for (int i = 0; i < 3; i++) fg[3 * conn[e][a] + i] += fe[3 * a + i];
      }
      const real V = volume(xg);
      EXPECT(inward ? V < -7 : V > 7, "%s inward=%d: volume %.6g", kernel_name(type), inward, V);
      real net[3] = {0, 0, 0}, err = 0, fn = 0, work = 0;
      const real h = 1e-6;
      for (int k = 0; k < used_n; k++)
        for (int i = 0; i < 3; i++) {
          net[i] += fg[3 * k + i];
          if (fg[3 * k + i] == 0 && xg[3 * k] == 0 && xg[3 * k + 1] == 0 && xg[3 * k + 2] == 0) continue;
          const real x0 = xg[3 * k + i];
          xg[3 * k + i] = x0 + h; const real Vp = volume(xg);
          xg[3 * k + i] = x0 - h; const real Vm = volume(xg);
          xg[3 * k + i] = x0;
          const real want = -p * (Vp - Vm) / (2 * h);
          err += (fg[3 * k + i] - want) * (fg[3 * k + i] - want); fn += want * want;
          work += fg[3 * k + i] * x0;
        }
      EXPECT(sqrt(err / fn) < 1e-7, "%s inward=%d: |f + p dV/dx| / |p dV/dx| = %.3e", kernel_name(type), inward, sqrt(err / fn));
      EXPECT(norm(3, net) < 1e-11 * sqrt(fn), "%s inward=%d: net force %.3e", kernel_name(type), inward, norm(3, net));
      EXPECT(inward ? work > 0 : work < 0, "%s inward=%d: pressure pushes the wrong way", kernel_name(type), inward);
    }
  return nfail ? 1 : 0;
}

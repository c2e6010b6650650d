/* enclosure.c: closed pressure-loaded surfaces and their enclosed volumes.
 *   V(x) = sum_e -(1/3) int_e (x - c).n da      (n the node-order normal; pressure_volume_elem)
 * By the divergence theorem this is the volume the interpolated surface encloses, whatever the
 * point c, when the surface is closed and consistently oriented: each edge between corner nodes
 * used by exactly two elements, in opposite directions (mid-side nodes are shared with the
 * edge). The sign is that of the pressure's work: p dV = the virtual work of the follower load,
 * so a positive pressure in a closed bag whose normals point inwards (the airbag's) has V > 0. */
#include "enclosure.h"
#include "error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int corners(int type) { return type == ELEM_M3D3 || type == ELEM_M3D6 ? 3 : 4; }

typedef struct { gidx lo, hi, e; int dir; } edge;

static int edge_cmp(const void *pa, const void *pb)
{
  const edge *a = pa, *b = pb;
  if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
  return a->e < b->e ? -1 : a->e > b->e;
}

static gidx root(gidx *up, gidx i)
{
  while (up[i] != i) i = up[i] = up[up[i]];
  return i;
}

/* loaded[e]: some step's *DLOAD P loads membrane e */
static unsigned char *pressure_loaded(const model *m)
{
  unsigned char *loaded = ps_calloc((size_t)m->nelem + 1, 1);
  for (int s = 0; s < m->nstep; s++)
    for (int k = 0; k < m->steps[s].ndload; k++) {
      const dload *dl = &m->steps[s].dloads[k];
      if (dl->kind != DLOAD_P) continue;
      const set *es = &m->elsets[dl->elset];
      for (gidx i = 0; i < es->n; i++) loaded[es->idx[i]] |= kernel_is_membrane(m->etype[es->idx[i]]);
    }
  return loaded;
}

/* esurf[e] = the closed component of loaded element e (numbered by their first element), -1
 * for the others; returns the number of closed components */
static int closed_components(const model *m, const unsigned char *loaded, int *esurf)
{
  gidx ne = 0;
  for (gidx e = 0; e < m->nelem; e++) if (loaded[e]) ne += corners(m->etype[e]);
  edge *ed = ps_malloc((size_t)(ne + 1) * sizeof *ed);
  gidx *up = ps_malloc((size_t)(m->nelem + 1) * sizeof *up);
  unsigned char *open = ps_calloc((size_t)m->nelem + 1, 1);
  ne = 0;
  for (gidx e = 0; e < m->nelem; e++) {
    up[e] = e;
    if (!loaded[e]) continue;
    const gidx *c = m->eind + m->eptr[e];
    const int nc = corners(m->etype[e]);
    for (int a = 0; a < nc; a++) {
      const gidx p = c[a], q = c[(a + 1) % nc];
      if (p == q) open[e] = 1;   /* a collapsed edge closes nothing */
      ed[ne++] = (edge){p < q ? p : q, p < q ? q : p, e, p < q ? 1 : -1};
    }
  }
  qsort(ed, (size_t)ne, sizeof *ed, edge_cmp);
  for (gidx i = 0, j; i < ne; i = j) {
    for (j = i + 1; j < ne && ed[j].lo == ed[i].lo && ed[j].hi == ed[i].hi; j++) {
      const gidx a = root(up, ed[i].e), b = root(up, ed[j].e);
      if (a != b) up[a < b ? b : a] = a < b ? a : b;
    }
    if (j - i != 2 || ed[i].dir + ed[i + 1].dir != 0) open[ed[i].e] = 1;
  }
  for (gidx e = 0; e < m->nelem; e++) if (loaded[e] && open[e]) open[root(up, e)] = 1;
  int n = 0;
  for (gidx e = 0; e < m->nelem; e++) {
    esurf[e] = -1;
    if (!loaded[e]) continue;
    const gidx r = root(up, e);
    if (open[r]) continue;
    if (r == e) esurf[e] = n++;   /* the root is the component's smallest element */
    else esurf[e] = esurf[r];
  }
  free(ed); free(up); free(open);
  return n;
}

void enclosure_find(const model *m, real eps, enclosure *en)
{
  memset(en, 0, sizeof *en);
  unsigned char *loaded = pressure_loaded(m);
  en->esurf = ps_malloc((size_t)(m->nelem + 1) * sizeof *en->esurf);
  const int ns = en->nsurf = closed_components(m, loaded, en->esurf);
  free(loaded);
  en->nstep = m->nstep;
  en->c = ps_calloc((size_t)(3 * ns + 1), sizeof(real));
  en->A0 = ps_calloc((size_t)ns + 1, sizeof(real));
  en->V0 = ps_calloc((size_t)ns + 1, sizeof(real));
  en->orient = ps_calloc((size_t)(m->nstep * ns + 1), 1);
  en->inflates = ps_calloc((size_t)(m->nstep * ns + 1), 1);
  if (ns == 0) return;
  real *cnt = ps_calloc((size_t)ns, sizeof(real)), X[3 * KERN_MAX_NODES];
  for (gidx e = 0; e < m->nelem; e++) {
    const int k = en->esurf[e];
    if (k < 0) continue;
    for (gidx a = m->eptr[e]; a < m->eptr[e + 1]; a++, cnt[k]++)
      for (int i = 0; i < 3; i++) en->c[3 * k + i] += m->X[3 * m->eind[a] + i];
  }
  for (int k = 0; k < ns; k++) for (int i = 0; i < 3; i++) en->c[3 * k + i] /= cnt[k];
  for (gidx e = 0; e < m->nelem; e++) {
    const int k = en->esurf[e];
    if (k < 0) continue;
    const int nn = (int)(m->eptr[e + 1] - m->eptr[e]);
    for (int a = 0; a < nn; a++)
      for (int i = 0; i < 3; i++) X[3 * a + i] = m->X[3 * m->eind[m->eptr[e] + a] + i];
    real a;
    en->V0[k] += pressure_volume_elem(m->etype[e], X, NULL, en->c + 3 * k, &a);
    en->A0[k] += a;
  }
  /* orientation per step: V0's sign where it is clear, else the step's pressure's */
  for (int s = 0; s < m->nstep; s++) {
    for (int k = 0; k < ns; k++) cnt[k] = 0;
    for (int j = 0; j < m->steps[s].ndload; j++) {
      const dload *dl = &m->steps[s].dloads[j];
      if (dl->kind != DLOAD_P) continue;
      const set *es = &m->elsets[dl->elset];
      for (gidx i = 0; i < es->n; i++)
        if (en->esurf[es->idx[i]] >= 0) cnt[en->esurf[es->idx[i]]] += dl->value;
    }
    for (int k = 0; k < ns; k++) {
      const real tol = eps * pow(en->A0[k], 1.5);
      const signed char o = en->V0[k] > tol ? 1 : en->V0[k] < -tol ? -1 : cnt[k] > 0 ? 1 : -1;
      en->orient[s * ns + k] = cnt[k] != 0 ? o : 0;
      en->inflates[s * ns + k] = cnt[k] * o > 0;
    }
  }
  free(cnt);
}

void enclosure_volumes_local(const enclosure *en, const decomp *d, const real *u, real *VA)
{
  if (en->nsurf == 0) return;
  real ue[3 * KERN_MAX_NODES];
  for (int bi = 0; bi < d->nblock; bi++) {
    const elem_block *b = &d->blocks[bi];
    if (!kernel_is_membrane(b->type)) continue;
    for (lidx i = 0; i < b->nelem; i++) {
      const int k = en->esurf[b->gelem[i]];
      if (k < 0) continue;
      const lidx *c = b->conn + (size_t)i * b->nnode;
      for (int a = 0; a < b->nnode; a++)
        for (int j = 0; j < 3; j++) ue[3 * a + j] = u[3 * c[a] + j];
      real a;
      VA[2 * k] += pressure_volume_elem(b->type, b->X + (size_t)i * b->ndof, ue, en->c + 3 * k, &a);
      VA[2 * k + 1] += a;
    }
  }
}

int enclosure_inside_out(const enclosure *en, int s, real eps, real eps_area, const real *VA, char *why, size_t nwhy)
{
  for (int k = 0; k < en->nsurf && s >= 0 && s < en->nstep; k++) {
    const int o = en->orient[s * en->nsurf + k];
    const real V = o * VA[2 * k], A = VA[2 * k + 1], A0 = en->A0[k];
    if (o == 0) continue;
    if (V < -eps * pow(A0, 1.5))
      snprintf(why, nwhy, "a closed pressure-loaded surface turned inside out (enclosed volume %.3g of reference area %.3g)",
               V, A0);
    else if (en->inflates[s * en->nsurf + k] && A < eps_area * A0)
      snprintf(why, nwhy, "a closed pressure-loaded surface collapsed (area %.3g of reference area %.3g)", A, A0);
    else continue;
    return k;
  }
  return -1;
}

void enclosure_free(enclosure *en)
{
  free(en->esurf); free(en->c); free(en->A0); free(en->V0); free(en->orient); free(en->inflates);
  memset(en, 0, sizeof *en);
}

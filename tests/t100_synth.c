/* t100_synth: the synthetic G12-like model the balance tests use is what they assume —
 * the study's counts in deck order, valid connectivity, every node used, one connected
 * piece (cables reach the canopy through shared nodes). */
#include "lib/synth_util.h"

int main(void)
{
  model m;
  synth_g12(&m);
  gidx c[ELEM_NTYPES];
  model_type_counts(&m, c);
  SYNTH_ASSERT(c[ELEM_M3D9] == 2182 && c[ELEM_T3D2] == 3037 && c[ELEM_MASS] == 9,
               "counts %lld %lld %lld", (long long)c[ELEM_M3D9], (long long)c[ELEM_T3D2],
               (long long)c[ELEM_MASS]);
  for (gidx e = 1; e < m.nelem; e++)
    SYNTH_ASSERT(m.etype[e] >= m.etype[e - 1], "deck order not membranes-cables-masses at %lld",
                 (long long)e);
  char *used = calloc((size_t)m.nnode, 1);
  for (gidx k = 0; k < m.eptr[m.nelem]; k++) {
    SYNTH_ASSERT(m.eind[k] >= 0 && m.eind[k] < m.nnode, "node index out of range");
    used[m.eind[k]] = 1;
  }
  for (gidx n = 0; n < m.nnode; n++) SYNTH_ASSERT(used[n], "node %lld unused", (long long)n);
  /* connectivity: union-find over element nodes */
  gidx *par = malloc((size_t)m.nnode * sizeof *par);
  for (gidx n = 0; n < m.nnode; n++) par[n] = n;
  for (gidx e = 0; e < m.nelem; e++)
    for (gidx k = m.eptr[e] + 1; k < m.eptr[e + 1]; k++) {
      gidx a = m.eind[m.eptr[e]], b = m.eind[k];
      while (par[a] != a) a = par[a] = par[par[a]];
      while (par[b] != b) b = par[b] = par[par[b]];
      if (a != b) par[a < b ? b : a] = a < b ? a : b;
    }
  for (gidx n = 0; n < m.nnode; n++) {
    gidx a = n;
    while (par[a] != a) a = par[a];
    SYNTH_ASSERT(a == 0, "node %lld not connected to node 0", (long long)n);
  }
  SYNTH_ASSERT(m.nnode > 9000 && m.nnode < 13000, "G12-like node count %lld (study: 9633)",
               (long long)m.nnode);
  free(par); free(used);
  model_destroy(&m);
  return 0;
}

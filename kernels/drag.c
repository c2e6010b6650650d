/* drag.c: line drag on cables and gravity on every element with mass.
 *   drag     f_a = -c (L/2) (v_a - v_air),  Cd = -df/dv = c (L/2) I (per node block)
 *   gravity  f_a = m_a g  (lumped masses) */
#include <math.h>
#include "kernel.h"

int drag_force_elem(const real *X, const real *v, real c, const real vair[3], real *f,
                    real *Cd)
{
  real z = 0;
  for (int i = 0; i < 6; i++) z += X[i] * 0 + v[i] * 0;
  if (z != 0 || !isfinite(c)) return KERN_NONFINITE;
  const real dx = X[3] - X[0], dy = X[4] - X[1], dz = X[5] - X[2];
  const real L = sqrt(dx * dx + dy * dy + dz * dz);
  if (!(L > 0)) return KERN_INVERTED;
  const real ch = 0.5 * c * L;
  for (int a = 0; a < 2; a++)
    for (int i = 0; i < 3; i++) f[3 * a + i] = -ch * (v[3 * a + i] - vair[i]);
  if (Cd)
    for (int p = 0; p < 6; p++)
      for (int q = 0; q < 6; q++) Cd[6 * p + q] = p == q ? ch : 0;
  return KERN_OK;
}

void gravity_force_elem(int nnode, const real *m, const real g[3], real *f)
{
  for (int a = 0; a < nnode; a++)
    for (int i = 0; i < 3; i++) f[3 * a + i] = m[a] * g[i];
}

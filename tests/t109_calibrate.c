/* t109_calibrate: calibrate_weights times every cost class (a short budget here) and returns
 * positive, finite costs in a sane order — a Q9 membrane dearer than a T3 and than a cable,
 * a cable dearer than a point mass — that survive a write/read round trip. (The element
 * pass it times needs MPI: a singleton MPI_Init here.) */
#include "lib/synth_util.h"
#include "amg.h"
#include "calibrate.h"
#include <math.h>
#include <mpi.h>

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  balance_weights w, r;
  SYNTH_ASSERT(calibrate_weights(&w, 0.4) == 0, "%s", ps_errmsg());
  for (int t = 0; t < ELEM_NTYPES; t++)
    SYNTH_ASSERT(w.cost[t] > 0 && isfinite(w.cost[t]), "type %d cost %g", t, w.cost[t]);
  for (int t = 0; t < ELEM_NMEMB; t++)
    SYNTH_ASSERT(w.cost_wrinkle[t] > 0 && isfinite(w.cost_wrinkle[t]), "wrinkle %d cost %g", t, w.cost_wrinkle[t]);
  SYNTH_ASSERT(w.cost[ELEM_M3D9] > w.cost[ELEM_M3D3] && w.cost[ELEM_M3D9] > w.cost[ELEM_T3D2] &&
               w.cost[ELEM_M3D4] > w.cost[ELEM_T3D2] && w.cost[ELEM_T3D2] > w.cost[ELEM_MASS],
               "order: M3D3 %g M3D4 %g M3D9 %g T3D2 %g MASS %g", w.cost[0], w.cost[1], w.cost[2],
               w.cost[ELEM_T3D2], w.cost[ELEM_MASS]);
  SYNTH_ASSERT(strstr(w.source, "calibrated on"), "source '%s'", w.source);
  if (getenv("T109_VERBOSE"))
    printf("M3D3 %.1f M3D4 %.1f M3D9 %.1f T3D2 %.1f MASS %.1f wrinkle %.1f %.1f %.1f ns\n", w.cost[0],
           w.cost[1], w.cost[2], w.cost[ELEM_T3D2], w.cost[ELEM_MASS], w.cost_wrinkle[0], w.cost_wrinkle[1], w.cost_wrinkle[2]);
  const char *path = "/tmp/t109_weights";
  SYNTH_ASSERT(balance_weights_write(path, &w) == 0, "%s", ps_errmsg());
  SYNTH_ASSERT(balance_weights_read(path, &r) == 0, "%s", ps_errmsg());
  for (int t = 0; t < ELEM_NTYPES; t++)
    SYNTH_ASSERT(fabs(r.cost[t] - w.cost[t]) <= 1e-5 * w.cost[t], "round trip type %d", t);
  remove(path);
  amg_library_finalize();
  MPI_Finalize();
  return 0;
}

/* t111_calibrate_pass: `parasol calibrate` times the element phase as a run executes it (the
 * element pass with matrices, loads, gather and the local block assembly), not the kernel alone.
 * Structural assertions, with margins far outside timing noise:
 *   - every class with an element matrix has a positive assembly part, smaller than its weight;
 *   - the weight is at least the kernel alone (the pass calls it once per element), and for a
 *     cable, whose kernel is a few dozen ns beside a 6x6 store, gather and 4 CSR blocks,
 *     at least 1.5x it (measured ~4.8x; the kernel-only calibration gave exactly 1x);
 *   - a membrane's force-only pass is cheaper than its weight (no tangent, no assembly);
 *   - the written file keeps the documented format: every line not a comment is exactly
 *     "TYPE ns"; the kernel/assembly/force-only figures are comments; it reads back to the
 *     same weights, and the extra figures stay unread (0). */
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
  static const char *const nm[ELEM_NTYPES + ELEM_NMEMB] = {"M3D3", "M3D4", "M3D9", "M3D6", "M3D8", "T3D2",
                                                  "MASS", "M3D3_WRINKLE", "M3D4_WRINKLE", "M3D9_WRINKLE",
                                                  "M3D6_WRINKLE", "M3D8_WRINKLE"};
  for (int k = 0; k < ELEM_NTYPES + ELEM_NMEMB; k++) {
    double c = k < ELEM_NTYPES ? w.cost[k] : w.cost_wrinkle[k - ELEM_NTYPES];
    SYNTH_ASSERT(c > 0 && isfinite(c) && w.kernel[k] > 0 && isfinite(w.kernel[k]),
                 "%s: weight %g kernel %g", nm[k], c, w.kernel[k]);
    if (k != ELEM_MASS) {
      SYNTH_ASSERT(w.assemble[k] > 0 && w.assemble[k] < c, "%s: assembly %g of weight %g", nm[k],
                   w.assemble[k], c);
      SYNTH_ASSERT(c >= w.kernel[k], "%s: weight %g below the kernel alone %g", nm[k], c, w.kernel[k]);
    }
    if (k != ELEM_MASS && k != ELEM_T3D2)
      SYNTH_ASSERT(w.force_only[k] > 0 && w.force_only[k] < c, "%s: force-only %g, weight %g", nm[k],
                   w.force_only[k], c);
  }
  SYNTH_ASSERT(w.cost[ELEM_T3D2] >= 1.5 * w.kernel[ELEM_T3D2],
               "T3D2 weight %g ns is not the element phase (kernel alone %g ns)", w.cost[ELEM_T3D2],
               w.kernel[ELEM_T3D2]);
  SYNTH_ASSERT(w.cable_drag > 0, "drag cable %g", w.cable_drag);
  if (getenv("T111_VERBOSE"))
    for (int k = 0; k < ELEM_NTYPES + ELEM_NMEMB; k++)
      printf("%-13s weight %10.1f kernel %10.1f assembly %10.1f force-only %10.1f\n", nm[k],
             k < ELEM_NTYPES ? w.cost[k] : w.cost_wrinkle[k - ELEM_NTYPES], w.kernel[k], w.assemble[k],
             w.force_only[k]);

  const char *path = "/tmp/t111_weights";
  SYNTH_ASSERT(balance_weights_write(path, &w) == 0, "%s", ps_errmsg());
  FILE *f = fopen(path, "r");
  SYNTH_ASSERT(f, "cannot read %s back", path);
  char line[512];
  int entries = 0, kernel_comment = 0;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#') { if (strstr(line, "kernel")) kernel_comment = 1; continue; }
    char name[64], extra[8];
    double v;
    SYNTH_ASSERT(sscanf(line, "%63s %lf %7s", name, &v, extra) == 2 && v > 0,
                 "not 'TYPE ns': %s", line);
    entries++;
  }
  fclose(f);
  SYNTH_ASSERT(entries == ELEM_NTYPES + ELEM_NMEMB && kernel_comment, "%d entries, kernel comment %d", entries,
               kernel_comment);
  SYNTH_ASSERT(balance_weights_read(path, &r) == 0, "%s", ps_errmsg());
  for (int t = 0; t < ELEM_NTYPES; t++)
    SYNTH_ASSERT(fabs(r.cost[t] - w.cost[t]) <= 1e-5 * w.cost[t] && r.kernel[t] == 0, "round trip type %d", t);
  for (int t = 0; t < ELEM_NMEMB; t++)
    SYNTH_ASSERT(fabs(r.cost_wrinkle[t] - w.cost_wrinkle[t]) <= 1e-5 * w.cost_wrinkle[t], "round trip wrinkle %d", t);
  remove(path);
  amg_library_finalize();
  MPI_Finalize();
  return 0;
}

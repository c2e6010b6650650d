/* bench.c: kernel micro-benchmark — ns per element call for each element type and kernel.
 *
 *   build/experiments/kernels/bench [--csv] [--time SECONDS] [--batch N] [--only SUBSTRING]
 *
 * Each case runs one kernel over a batch of N distinct elements (curved, distorted, rotated,
 * deformed by a few per cent stretch and shear, so wrinkled cases really mix taut, wrinkled
 * and slack points) until at least SECONDS of process CPU time (CLOCK_PROCESS_CPUTIME_ID)
 * have passed; that is repeated 5 times and the fastest repetition is reported (the others
 * are noise from a shared machine). Validation: the optimized Q4 force+tangent must equal the
 * _ref twin on the batch (PASSED/FAILED in the report). --csv prints
 * case,type,kernel,wrinkle,ns_per_elem,calls on stdout instead of the table. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "kernel.h"

#define MAXB 256
static real Xb[MAXB][27], ub[MAXB][27];
static int batch = 64;
static double min_time = 0.1;
static volatile real sink;

static unsigned long long rs = 0x9E3779B97F4A7C15ull;
static real rnd(void)
{
  rs ^= rs << 13; rs ^= rs >> 7; rs ^= rs << 17;
  return (real)(rs >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* a batch of membrane (or cable) elements; mode 0 taut biaxial, 1 mixed (uniaxial/shear) */
static void make_batch(int type, int mode)
{
  static const real pq[18] = {-1, -1, 1, -1, 1, 1, -1, 1, 0, -1, 1, 0, 0, 1, -1, 0, 0, 0};
  static const real pt[6] = {0, 0, 1, 0, 0, 1};
  const int nn = kernel_nnode(type);
  for (int e = 0; e < batch; e++) {
    const real c = cos(e * 0.37), s = sin(e * 0.37), h = 0.01 * (1 + e % 7);
    const real f11 = mode ? 1.03 + 0.02 * rnd() : 1.02 + 0.01 * rnd();
    const real f22 = mode ? 0.98 + 0.02 * rnd() : 1.01 + 0.005 * rnd();
    const real f12 = 0.03 * rnd();
    for (int a = 0; a < nn; a++) {
      real x, y;
      if (type == ELEM_T3D2) { x = h * a; y = 0.2 * h * a; }
      else if (type == ELEM_MASS) { x = y = 0; }
      else {
        const real *p = type == ELEM_M3D3 ? pt : pq;
        x = h * (p[2 * a] + 0.1 * rnd()); y = h * (p[2 * a + 1] + 0.1 * rnd());
      }
      const real z = 3 * (x * x + y * y) + 0.01 * e;
      real *X = Xb[e] + 3 * a, *u = ub[e] + 3 * a;
      X[0] = c * x - s * z; X[1] = y; X[2] = s * x + c * z;
      const real dx = (f11 - 1) * x + f12 * y, dy = (f22 - 1) * y;
      u[0] = c * dx + 1e-4 * h * rnd(); u[1] = dy + 1e-4 * h * rnd(); u[2] = s * dx + 1e-4 * h * rnd();
    }
  }
}

typedef void (*kern_fn)(int e, int type, int wr);
static real r_[27], K_[729], m_[9];

static void k_membrane_f(int e, int type, int wr)
{
  membrane_sec sec = {2.068e8, 0.3, 3.048e-5, 900, wr, 0, 0};
  unsigned char ws[9];
  membrane_force_elem(type, Xb[e], ub[e], &sec, 0, r_, NULL, ws);
  sink += r_[0];
}
static void k_membrane_fk(int e, int type, int wr)
{
  membrane_sec sec = {2.068e8, 0.3, 3.048e-5, 900, wr, 0, 0};
  unsigned char ws[9];
  membrane_force_elem(type, Xb[e], ub[e], &sec, 0, r_, K_, ws);
  sink += r_[0] + K_[7];
}
/* the solver's path: the reference geometry cached once (membrane_geom_elem, not timed
 * after the first call of a case), membrane_force_elem_geo per call */
static real Gb[MAXB][KERN_MAX_GP * (2 * KERN_MAX_NODES + 7)];
static int gb_type = -1;
static void k_membrane_geo(int e, int type, int wr, int withK)
{
  if (gb_type != type) {
    for (int k = 0; k < MAXB; k++) membrane_geom_elem(type, Xb[k], Gb[k]);
    gb_type = type;
  }
  membrane_sec sec = {2.068e8, 0.3, 3.048e-5, 900, wr, 0, 0};
  unsigned char ws[9];
  membrane_force_elem_geo(type, Gb[e], ub[e], &sec, 0, r_, withK ? K_ : NULL, ws);
  sink += r_[0] + (withK ? K_[7] : 0);
}
static void k_membrane_fg(int e, int type, int wr) { k_membrane_geo(e, type, wr, 0); }
static void k_membrane_fkg(int e, int type, int wr) { k_membrane_geo(e, type, wr, 1); }
static void k_membrane_fk_ref(int e, int type, int wr)
{
  membrane_sec sec = {2.068e8, 0.3, 3.048e-5, 900, wr, 0, 0};
  membrane_force_elem_ref(type, Xb[e], ub[e], &sec, 0, r_, K_, NULL);
  sink += r_[0] + K_[7];
}
static void k_pressure_f(int e, int type, int wr)
{ (void)wr; pressure_force_elem(type, Xb[e], ub[e], 23.94, r_, NULL); sink += r_[0]; }
static void k_pressure_fk(int e, int type, int wr)
{ (void)wr; pressure_force_elem(type, Xb[e], ub[e], 23.94, r_, K_); sink += r_[0] + K_[5]; }
static void k_pressure_fv(int e, int type, int wr)
{ (void)wr; pressure_force_elem_valid(type, Xb[e], ub[e], 23.94, r_, NULL); sink += r_[0]; }
static void k_pressure_fkv(int e, int type, int wr)
{ (void)wr; pressure_force_elem_valid(type, Xb[e], ub[e], 23.94, r_, K_); sink += r_[0] + K_[5]; }
static void k_cable_f(int e, int type, int wr)
{
  (void)type; cable_sec sec = {2.068e8, 4.65e-5, 900, wr, 0};
  cable_force_elem(Xb[e], ub[e], &sec, r_, NULL, NULL); sink += r_[0];
}
static void k_cable_fk(int e, int type, int wr)
{
  (void)type; cable_sec sec = {2.068e8, 4.65e-5, 900, wr, 0};
  cable_force_elem(Xb[e], ub[e], &sec, r_, K_, NULL); sink += r_[0] + K_[7];
}
static void k_drag(int e, int type, int wr)
{
  (void)type; (void)wr; const real va[3] = {0, 0, -1};
  drag_force_elem(Xb[e], ub[e], 0.5, va, r_, K_); sink += r_[0];
}
static void k_mass_lumped(int e, int type, int wr)
{ (void)wr; mass_lumped_elem(type, Xb[e], 900, type == ELEM_MASS ? 10.0 : 1e-3, m_); sink += m_[0]; }
static void k_gravity(int e, int type, int wr)
{
  (void)wr; const real g[3] = {0, 0, -9.81};
  m_[0] = 1 + e; gravity_force_elem(kernel_nnode(type), m_, g, r_); sink += r_[2];
}

static double time_case(kern_fn fn, int type, int wr, long *calls_out)
{
  double best = 1e30;
  long calls = 0;
  for (int rep = 0; rep < 5; rep++) {
    long n = 0;
    const double t0 = cpu_now();
    double t;
    do {
      for (int e = 0; e < batch; e++) fn(e, type, wr);
      n += batch;
    } while ((t = cpu_now() - t0) < min_time);
    if (t / n < best) best = t / n;
    calls += n;
  }
  *calls_out = calls;
  return best * 1e9;
}

int main(int argc, char **argv)
{
  int csv = 0;
  const char *only = NULL;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--csv")) csv = 1;
    else if (!strcmp(argv[i], "--time") && i + 1 < argc) min_time = atof(argv[++i]);
    else if (!strcmp(argv[i], "--batch") && i + 1 < argc) batch = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else { fprintf(stderr, "usage: %s [--csv] [--time SECONDS] [--batch N] [--only SUBSTRING]\n", argv[0]); return 1; }
  }
  if (batch < 1 || batch > MAXB) batch = 64;
  static const struct { const char *name; int type; kern_fn fn; int wr, mode; const char *kern; } cases[] = {
    {"M3D3 force", ELEM_M3D3, k_membrane_f, 0, 0, "force"},
    {"M3D3 force+tangent", ELEM_M3D3, k_membrane_fk, 0, 0, "force+tangent"},
    {"M3D3 force wrinkling", ELEM_M3D3, k_membrane_f, 1, 1, "force"},
    {"M3D3 force+tangent wrinkling", ELEM_M3D3, k_membrane_fk, 1, 1, "force+tangent"},
    {"M3D4 force", ELEM_M3D4, k_membrane_f, 0, 0, "force"},
    {"M3D4 force+tangent", ELEM_M3D4, k_membrane_fk, 0, 0, "force+tangent"},
    {"M3D4 force wrinkling", ELEM_M3D4, k_membrane_f, 1, 1, "force"},
    {"M3D4 force+tangent wrinkling", ELEM_M3D4, k_membrane_fk, 1, 1, "force+tangent"},
    {"M3D4 force+tangent _ref", ELEM_M3D4, k_membrane_fk_ref, 0, 0, "force+tangent_ref"},
    {"M3D4 force wrinkling (geo)", ELEM_M3D4, k_membrane_fg, 1, 1, "force_geo"},
    {"M3D4 force+tangent wrinkling (geo)", ELEM_M3D4, k_membrane_fkg, 1, 1, "force+tangent_geo"},
    {"M3D9 force", ELEM_M3D9, k_membrane_f, 0, 0, "force"},
    {"M3D9 force+tangent", ELEM_M3D9, k_membrane_fk, 0, 0, "force+tangent"},
    {"M3D9 force wrinkling", ELEM_M3D9, k_membrane_f, 1, 1, "force"},
    {"M3D9 force+tangent wrinkling", ELEM_M3D9, k_membrane_fk, 1, 1, "force+tangent"},
    {"T3D2 force", ELEM_T3D2, k_cable_f, 0, 0, "force"},
    {"T3D2 force+tangent", ELEM_T3D2, k_cable_fk, 0, 0, "force+tangent"},
    {"T3D2 force+tangent tension-only", ELEM_T3D2, k_cable_fk, 1, 1, "force+tangent"},
    {"T3D2 drag (f + Cd)", ELEM_T3D2, k_drag, 0, 0, "drag"},
    {"MASS lumped mass", ELEM_MASS, k_mass_lumped, 0, 0, "mass"},
    {"MASS gravity", ELEM_MASS, k_gravity, 0, 0, "gravity"},
    {"M3D3 pressure force", ELEM_M3D3, k_pressure_f, 0, 0, "pressure"},
    {"M3D3 pressure force+Kl", ELEM_M3D3, k_pressure_fk, 0, 0, "pressure+stiffness"},
    {"M3D4 pressure force", ELEM_M3D4, k_pressure_f, 0, 0, "pressure"},
    {"M3D4 pressure force+Kl", ELEM_M3D4, k_pressure_fk, 0, 0, "pressure+stiffness"},
    {"M3D4 pressure force (valid)", ELEM_M3D4, k_pressure_fv, 0, 0, "pressure_valid"},
    {"M3D4 pressure force+Kl (valid)", ELEM_M3D4, k_pressure_fkv, 0, 0, "pressure+stiffness_valid"},
    {"M3D9 pressure force", ELEM_M3D9, k_pressure_f, 0, 0, "pressure"},
    {"M3D9 pressure force+Kl", ELEM_M3D9, k_pressure_fk, 0, 0, "pressure+stiffness"},
    {"M3D4 lumped mass", ELEM_M3D4, k_mass_lumped, 0, 0, "mass"},
  };
  const int nc = (int)(sizeof cases / sizeof cases[0]);
  /* validation: optimized == _ref on a mixed Q4 batch */
  make_batch(ELEM_M3D4, 1);
  real worst = 0;
  for (int e = 0; e < batch; e++) {
    membrane_sec sec = {2.068e8, 0.3, 3.048e-5, 900, 1, 0, 0};
    static real r1[27], K1[729], r2[27], K2[729];
    membrane_force_elem(ELEM_M3D4, Xb[e], ub[e], &sec, 0, r1, K1, NULL);
    membrane_force_elem_ref(ELEM_M3D4, Xb[e], ub[e], &sec, 0, r2, K2, NULL);
    real d = 0, n = 0;
    for (int i = 0; i < 144; i++) { d += (K1[i] - K2[i]) * (K1[i] - K2[i]); n += K2[i] * K2[i]; }
    if (sqrt(d / n) > worst) worst = sqrt(d / n);
  }
  const int valid = worst < 1e-12;
  if (csv) printf("case,type,kernel,wrinkle,ns_per_elem,calls\n");
  else printf("parasol kernel benchmark: ns per element call (fastest of 5 repetitions of >= %.3g s CPU, batch %d)\n\n"
              "  %-34s %12s %12s\n", min_time, batch, "case", "ns/elem", "calls");
  for (int c = 0; c < nc; c++) {
    long calls;
    if (only && !strstr(cases[c].name, only)) continue;
    make_batch(cases[c].type, cases[c].mode);
    const double ns = time_case(cases[c].fn, cases[c].type, cases[c].wr, &calls);
    if (csv) printf("%s,%s,%s,%d,%.2f,%ld\n", cases[c].name, kernel_name(cases[c].type), cases[c].kern, cases[c].wr, ns, calls);
    else printf("  %-34s %12.1f %12ld\n", cases[c].name, ns, calls);
  }
  if (!csv) printf("\nvalidation: M3D4 force+tangent optimized vs _ref, max rel. diff %.2e: %s\n", worst, valid ? "PASSED" : "FAILED");
  return valid ? 0 : 1;
}

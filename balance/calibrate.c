/* calibrate.c: `parasol calibrate` — time each element kernel on this machine and turn the
 * figures into cost weights. Kept apart from weights.c so that reading a weights file
 * never links element code. */
#include "internal.h"
#include "../src/error.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Thread CPU time: a neighbour stealing the core does not count against the kernel. */
static double calib_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Reference geometry (10 cm elements, Abaqus node order: corners, mid-sides, centre) and a
 * deformed state: taut = biaxial stretch 1 %/0.8 %; wrinkled = 2 % stretch in x, 1 %
 * shortening in y, so the tension-field branch runs; both with an out-of-plane bump. */
static int calib_membrane_state(int type, int wrinkled, real *X, real *u)
{
  static const real q9[9][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, 0}};
  static const real t3[3][2] = {{0, 0}, {2, 0}, {0, 2}};
  int nn = type == ELEM_M3D3 ? 3 : type == ELEM_M3D4 ? 4 : 9;
  for (int a = 0; a < nn; a++) {
    const real *p = type == ELEM_M3D3 ? t3[a] : q9[a];
    X[3 * a] = 0.05 * p[0]; X[3 * a + 1] = 0.05 * p[1]; X[3 * a + 2] = 0;
    real fx = wrinkled ? 0.02 : 0.01, fy = wrinkled ? -0.01 : 0.008;
    u[3 * a] = fx * X[3 * a] + 0.002 * X[3 * a + 1];
    u[3 * a + 1] = fy * X[3 * a + 1];
    u[3 * a + 2] = 0.01 * X[3 * a] * X[3 * a + 1] + 1e-4 * a;
  }
  return nn;
}

static volatile double calib_sink;

/* ns per call of one kernel: batches of n calls, the fastest of 5 batch rates after a
 * warm-up (the least disturbed figure; cache and frequency noise only ever slow a batch). kind: 0 membrane, 1 cable, 2 mass. */
static double calib_time(int kind, int type, int wrinkle, double budget)
{
  real X[27], u[27], r[27], K[729], mm[9];
  membrane_sec ms = {2.068e8, 0.3, 3.048e-4, 94.25 / 9.81, wrinkle};
  cable_sec cs = {2.068e8, 4.65e-5, 94.25 / 9.81, 1};
  unsigned char ws[9];
  int slack;
  const real g[3] = {0, 0, -9.81};
  if (kind == 0) calib_membrane_state(type, wrinkle, X, u);
  else {
    memset(X, 0, sizeof X); memset(u, 0, sizeof u);
    X[3] = 0.25; u[3] = 0.0025; u[4] = 0.001; u[5] = -0.002;
  }
  long n = 1;
  double rates[5];
  for (int b = -1; b < 5; b++) {
    double t0 = calib_now(), t1;
    for (;;) {
      for (long i = 0; i < n; i++) {
        u[0] += 1e-12;    /* a changing input keeps the call inside the loop */
        if (kind == 0) membrane_force_elem(type, X, u, &ms, 0, r, K, ws);
        else if (kind == 1) cable_force_elem(X, u, &cs, r, K, &slack);
        else { mass_lumped_elem(ELEM_MASS, X, 0, 998.0, mm); gravity_force_elem(1, mm, g, r); }
        calib_sink += r[0];
      }
      t1 = calib_now();
      if (t1 - t0 >= budget / 6 || b < 0) break;
      n *= 2;   /* batch too short to time: double it and retime */
      t0 = calib_now();
    }
    if (b >= 0) rates[b] = (t1 - t0) * 1e9 / (double)n;
  }
  double best = rates[0];
  for (int i = 1; i < 5; i++) if (rates[i] < best) best = rates[i];
  return best;
}

int balance_calibrate(balance_weights *w, double seconds)
{
  CHECK(seconds > 0, PS_EINPUT, "calibrate: time budget must be positive (got %g s)", seconds);
  balance_weights_default(w);
  double per = seconds / 8;   /* 3 membranes x 2 + cable + mass */
  for (int t = ELEM_M3D3; t <= ELEM_M3D9; t++) {
    w->cost[t] = calib_time(0, t, 0, per);
    w->cost_wrinkle[t] = calib_time(0, t, 1, per);
  }
  w->cost[ELEM_T3D2] = calib_time(1, ELEM_T3D2, 0, per);
  w->cost[ELEM_MASS] = calib_time(2, ELEM_MASS, 0, per);
  char host[64] = "this machine";
  if (gethostname(host, sizeof host) != 0) snprintf(host, sizeof host, "this machine");
  host[sizeof host - 1] = '\0';
  time_t now = time(NULL);
  char date[32] = "";
  strftime(date, sizeof date, "%Y-%m-%d %H:%M", localtime(&now));
  snprintf(w->source, sizeof w->source, "calibrated on %.60s, %s", host, date);
  for (int k = 0; k < ELEM_NTYPES; k++)
    CHECK(w->cost[k] > 0, PS_EINTERNAL, "calibrate: non-positive time for type %d", k);
  return 0;
}

/* run_util.h: helpers for tests that run whole decks in-process: write a deck, call
 * `parasol run` (run_command), read a node-history CSV back. */
#ifndef PARASOL_RUN_UTIL_H
#define PARASOL_RUN_UTIL_H

#include <math.h>
#include <mpi.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "error.h"
#include "model.h"
#include "run.h"
#include "scenes/scenes.h"

#define FAIL(...) do { fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
                       fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); \
                       MPI_Abort(MPI_COMM_WORLD, 1); exit(1); } while (0)

static inline int ru_rank(void) { int r; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }

/* Rank 0 writes text to path; everyone waits. */
static inline void ru_write(const char *path, const char *text)
{
  if (ru_rank() == 0) {
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f) != 0) FAIL("cannot write %s", path);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

/* Run `parasol run` with the given NULL-terminated arguments. */
static inline int ru_run(const char *first, ...)
{
  char *argv[64];
  int argc = 0;
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a && argc < 63; a = va_arg(ap, const char *)) argv[argc++] = (char *)a;
  va_end(ap);
  argv[argc] = NULL;
  return run_command(argc, argv);
}

/* Write the deck of scene `name` (default keys) to path; FAIL on any error. */
static inline void ru_gen_scene(const char *name, const char *path)
{
  FILE *f = fopen(path, "w");
  if (!f) FAIL("cannot write %s", path);
  if (scene_generate(name, 0, NULL, f) != 0) FAIL("gen %s: %s", name, ps_errmsg());
  if (fclose(f) != 0) FAIL("cannot write %s", path);
}

typedef struct { int n; double *t; long long *node; double *u; } ru_hist;  /* u: 3 per row */

static inline ru_hist ru_read_history(const char *path)
{
  ru_hist h = {0, NULL, NULL, NULL};
  FILE *f = fopen(path, "r");
  if (!f) FAIL("cannot read %s", path);
  char line[1024];
  if (!fgets(line, sizeof line, f) || strcmp(line, "time,node,u1,u2,u3\n") != 0) FAIL("%s: bad header '%s'", path, line);
  int cap = 0;
  while (fgets(line, sizeof line, f)) {
    if (h.n == cap) {
      cap = cap ? 2 * cap : 256;
      h.t = realloc(h.t, cap * sizeof *h.t); h.node = realloc(h.node, cap * sizeof *h.node);
      h.u = realloc(h.u, 3 * cap * sizeof *h.u);
    }
    if (sscanf(line, "%lf,%lld,%lf,%lf,%lf", &h.t[h.n], &h.node[h.n], &h.u[3 * h.n], &h.u[3 * h.n + 1],
               &h.u[3 * h.n + 2]) != 5) FAIL("%s: bad row '%s'", path, line);
    h.n++;
  }
  fclose(f);
  return h;
}

static inline void ru_free(ru_hist *h) { free(h->t); free(h->node); free(h->u); }

/* Hencky's clamped disc for a `gen hencky` model m (one material, section and pressure):
 * w0 = 0.65344 a (p a / (E t))^(1/3) with a the mean radius of the RIM nodes; *cid the CENTER
 * node's id. Returns q = p a / (E t). */
static inline double ru_hencky_w0(const model *m, double *w0, long long *cid)
{
  const double E = m->mats[0].E, t = m->secs[0].value, p = m->steps[0].dloads[0].value;
  int rim = model_find_nset(m, "RIM"), cen = model_find_nset(m, "CENTER");
  if (rim < 0 || cen < 0 || m->nsets[cen].n != 1) FAIL("deck lacks RIM or a one-node CENTER");
  double a = 0;
  for (gidx k = 0; k < m->nsets[rim].n; k++) {
    const double *X = m->X + 3 * m->nsets[rim].idx[k];
    a += sqrt(X[0] * X[0] + X[1] * X[1]) / (double)m->nsets[rim].n;
  }
  *cid = (long long)m->node_id[m->nsets[cen].idx[0]];
  const double q = p * a / (E * t);
  *w0 = 0.65344 * a * cbrt(q);
  return q;
}

/* A fresh scratch directory per test (and per rank count). */
static inline const char *ru_tmpdir(const char *tag)
{
  static char dir[256];
  int np;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  snprintf(dir, sizeof dir, "/tmp/parasol-test-%s-np%d", tag, np);
  if (ru_rank() == 0) {
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s && mkdir -p %s", dir, dir);
    if (system(cmd) != 0) FAIL("cannot make %s", dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

#endif

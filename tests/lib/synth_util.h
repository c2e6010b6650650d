/* synth_util.h: synthetic parachute-like models for the balance tests (t1xx), built by hand
 * so they need no deck reader. Deck order as the study's G12: membranes, then cables (line by
 * line), then point masses.
 *
 * synth_canopy(m, sectors, nmem, type, ncable, nmass, wrinkle):
 *   canopy: nmem membranes (ELEM_M3D9 or ELEM_M3D4) on a flat annulus of `sectors` gores,
 *   filled ring by ring outward (the last ring may be partial); suspension lines: ncable
 *   two-node cables split over min(sectors, ncable) lines from the skirt (the last full
 *   ring's outer edge) to one confluence node below; nmass MASS elements on the confluence
 *   and on the last node of lines 0, 1, … . wrinkle: the canopy material has *NO COMPRESSION.
 * synth_g12(m): the study's G12 counts: 64 gores, 2182 M3D9, 3037 T3D2, 9 MASS, wrinkling.
 */
#ifndef PARASOL_SYNTH_UTIL_H
#define PARASOL_SYNTH_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "balance.h"
#include "deck.h"
#include "error.h"
#include "scenes/scenes.h"

static inline gidx synth_new_node(model *m, gidx *cap, double x, double y, double z)
{
  if (m->nnode == *cap) {
    *cap = *cap ? 2 * *cap : 1024;
    m->X = ps_realloc(m->X, (size_t)*cap * 3 * sizeof *m->X);
    m->node_id = ps_realloc(m->node_id, (size_t)*cap * sizeof *m->node_id);
  }
  gidx n = m->nnode++;
  m->X[3 * n] = x; m->X[3 * n + 1] = y; m->X[3 * n + 2] = z;
  m->node_id[n] = n + 1;
  return n;
}

static inline void synth_canopy(model *m, int sectors, gidx nmem, int type, gidx ncable, int nmass,
                         int wrinkle)
{
  model_init(m);
  snprintf(m->path, sizeof m->path, "synthetic");
  int step = type == ELEM_M3D9 ? 2 : 1, nen = type == ELEM_M3D9 ? 9 : 4;
  gidx rings = (nmem + sectors - 1) / sectors, full = nmem / sectors;
  int na = sectors * step;                  /* periodic angular lattice */
  gidx nr = rings * step + 1;
  gidx *lat = malloc((size_t)na * (size_t)nr * sizeof *lat);
  for (gidx i = 0; i < (gidx)na * nr; i++) lat[i] = -1;
  gidx cap = 0;
  gidx ne = nmem + ncable + nmass;
  m->nelem = ne;
  m->etype = malloc((size_t)ne * sizeof *m->etype);
  m->esec = malloc((size_t)ne * sizeof *m->esec);
  m->elem_id = malloc((size_t)ne * sizeof *m->elem_id);
  m->eptr = malloc(((size_t)ne + 1) * sizeof *m->eptr);
  m->eind = malloc((size_t)(nmem * nen + 2 * ncable + nmass) * sizeof *m->eind);
  gidx at = 0, e = 0;
  double r0 = 0.5, dr = 9.0 / (double)(rings * step);
#define SYNTH_NODE(ia, jr) do { \
    int ia_ = (ia) % na; gidx jr_ = (jr), *slot = &lat[jr_ * na + ia_]; \
    if (*slot < 0) { double th = 2 * M_PI * ia_ / na, r = r0 + dr * (double)jr_; \
      *slot = synth_new_node(m, &cap, r * cos(th), r * sin(th), 0.2 * r); } \
    m->eind[at++] = *slot; } while (0)
  for (gidx k = 0; k < nmem; k++, e++) {
    int s = (int)(k % sectors);
    gidx ring = k / sectors;
    int a = s * step;
    gidx j = ring * step;
    m->eptr[e] = at;
    m->etype[e] = type; m->esec[e] = 0; m->elem_id[e] = e + 1;
    SYNTH_NODE(a, j); SYNTH_NODE(a + step, j); SYNTH_NODE(a + step, j + step); SYNTH_NODE(a, j + step);
    if (type == ELEM_M3D9) {
      SYNTH_NODE(a + 1, j); SYNTH_NODE(a + 2, j + 1); SYNTH_NODE(a + 1, j + 2);
      SYNTH_NODE(a, j + 1); SYNTH_NODE(a + 1, j + 1);
    }
  }
  gidx skirt = (full > 0 ? full : 1) * step;   /* outer edge of the last full ring */
  gidx conf = ncable || nmass ? synth_new_node(m, &cap, 0, 0, -15.0) : -1;
  int nlines = ncable < sectors ? (int)ncable : sectors;
  gidx *last = calloc((size_t)(nlines ? nlines : 1), sizeof *last);
  for (int l = 0; l < nlines; l++) {
    gidx nseg = ncable / nlines + (l < ncable % nlines);
    gidx top = lat[skirt * na + (l * step) % na];
    if (top < 0) top = lat[(skirt - step) * na + (l * step) % na];
    if (top < 0) top = 0;    /* tiny canopies: hang the line on the first node */
    double *xt = &m->X[3 * top], xa = xt[0], ya = xt[1], za = xt[2];
    gidx prev = top;
    for (gidx g = 0; g < nseg; g++, e++) {
      gidx next;
      if (g == nseg - 1) next = conf;
      else {
        double f = (double)(g + 1) / (double)nseg;
        next = synth_new_node(m, &cap, xa * (1 - f), ya * (1 - f), za + (-15.0 - za) * f);
      }
      m->eptr[e] = at;
      m->etype[e] = ELEM_T3D2; m->esec[e] = 1; m->elem_id[e] = e + 1;
      m->eind[at++] = prev; m->eind[at++] = next;
      if (g == nseg - 2) last[l] = next;
      prev = next;
    }
    if (nseg == 1) last[l] = conf;
  }
  for (int k = 0; k < nmass; k++, e++) {
    m->eptr[e] = at;
    m->etype[e] = ELEM_MASS; m->esec[e] = 2; m->elem_id[e] = e + 1;
    m->eind[at++] = k == 0 || nlines == 0 ? conf : last[(k - 1) % nlines];
  }
  m->eptr[e] = at;
#undef SYNTH_NODE
  free(lat); free(last);
  m->nmat = 2;
  m->mats = calloc(2, sizeof *m->mats);
  snprintf(m->mats[0].name, MODEL_NAME_LEN, "canopy");
  m->mats[0].E = 2.068e8; m->mats[0].nu = 0.3; m->mats[0].rho = 9.6; m->mats[0].has_elastic = 1;
  m->mats[0].no_compression = wrinkle;
  snprintf(m->mats[1].name, MODEL_NAME_LEN, "line");
  m->mats[1].E = 2.068e8; m->mats[1].nu = 0.3; m->mats[1].rho = 9.6; m->mats[1].has_elastic = 1;
  m->mats[1].no_compression = 1;
  m->nsec = 3;
  m->secs = calloc(3, sizeof *m->secs);
  m->secs[0] = (section){SEC_MEMBRANE, -1, 0, 3.048e-4, 0};
  m->secs[1] = (section){SEC_SOLID, -1, 1, 4.65e-5, 0};
  m->secs[2] = (section){SEC_MASS, -1, -1, 998.0, 0};
}

static inline void synth_g12(model *m) { synth_canopy(m, 64, 2182, ELEM_M3D9, 3037, 9, 1); }

#define SYNTH_FAIL(...) do { fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
    fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); exit(1); } while (0)
#define SYNTH_ASSERT(c, ...) do { if (!(c)) SYNTH_FAIL(__VA_ARGS__); } while (0)

/* The deck of scene NAME with its defaults (parasol gen NAME), written to path and read into m
 * (the file removed again); a failure ends the test. */
static inline void synth_scene_deck(const char *name, const char *path, model *m)
{
  FILE *f = fopen(path, "w");
  SYNTH_ASSERT(f, "cannot write %s", path);
  SYNTH_ASSERT(scene_generate(name, 0, NULL, f) == 0, "gen %s: %s", name, ps_errmsg());
  SYNTH_ASSERT(fclose(f) == 0, "cannot write %s", path);
  SYNTH_ASSERT(deck_read(path, m) == 0, "%s", ps_errmsg());
  remove(path);
}

#endif

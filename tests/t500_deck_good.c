/* t500_deck_good: tests/decks/good/all_keywords.inp parses into exactly the model it describes. */
#include "deck.h"
#include "error.h"
#include "kernel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fails;
#define EXPECT(cond) do { if (!(cond)) { fprintf(stderr, "t500:%d: expected %s\n", __LINE__, #cond); fails++; } } while (0)
#define EQ(a, b) do { long long x_ = (long long)(a), y_ = (long long)(b); \
  if (x_ != y_) { fprintf(stderr, "t500:%d: %s = %lld, expected %lld\n", __LINE__, #a, x_, y_); fails++; } } while (0)
#define REQ(a, b) do { double x_ = (a), y_ = (b); \
  if (x_ != y_) { fprintf(stderr, "t500:%d: %s = %.17g, expected %.17g\n", __LINE__, #a, x_, y_); fails++; } } while (0)

static void expect_set(const set *s, const char *name, gidx n, const gidx *idx, int line)
{
  if (strcmp(s->name, name) != 0) { fprintf(stderr, "t500:%d: set name '%s', expected '%s'\n", line, s->name, name); fails++; }
  if (s->n != n) { fprintf(stderr, "t500:%d: set %s has %lld members, expected %lld\n", line, name, (long long)s->n, (long long)n); fails++; return; }
  for (gidx i = 0; i < n; i++)
    if (s->idx[i] != idx[i]) { fprintf(stderr, "t500:%d: set %s member %lld = %lld, expected %lld\n", line, name, (long long)i, (long long)s->idx[i], (long long)idx[i]); fails++; }
}
#define SET(s, name, ...) do { const gidx v_[] = {__VA_ARGS__}; expect_set((s), (name), (gidx)(sizeof v_ / sizeof v_[0]), v_, __LINE__); } while (0)

static void expect_bc(const bc *b, gidx node, int dof, real value, int line)
{
  if (b->node != node || b->dof != dof || b->value != value) {
    fprintf(stderr, "t500:%d: bc (%lld, %d, %g), expected (%lld, %d, %g)\n", line, (long long)b->node, b->dof,
            b->value, (long long)node, dof, value);
    fails++;
  }
}
#define BC(b, n, d, v) expect_bc((b), (n), (d), (v), __LINE__)

int main(void)
{
  model m;
  const char *path = "tests/decks/good/all_keywords.inp";
  if (deck_read(path, &m) != PS_OK) { fprintf(stderr, "t500: %s\n", ps_errmsg()); return 1; }

  EXPECT(strcmp(m.path, path) == 0);
  EXPECT(strcmp(m.heading, "All keywords test deck") == 0);

  /* nodes: two blocks, deck order, 0-based indices */
  EQ(m.nnode, 15);
  const gidx ids[15] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 20, 21};
  for (int i = 0; i < 15; i++) { EQ(m.node_id[i], ids[i]); EQ(model_node_index(&m, ids[i]), i); }
  EQ(model_node_index(&m, 14), -1);
  REQ(m.X[3 * 9 + 0], 3); REQ(m.X[3 * 9 + 1], 0.5); REQ(m.X[3 * 14 + 2], -2);

  /* elements, including the M3D9 line continued over three lines */
  EQ(m.nelem, 7);
  const gidx eid[7] = {1, 2, 3, 10, 30, 31, 40};
  const int ety[7] = {ELEM_M3D4, ELEM_M3D3, ELEM_M3D3, ELEM_M3D9, ELEM_T3D2, ELEM_T3D2, ELEM_MASS};
  const gidx eptr[8] = {0, 4, 7, 10, 19, 21, 23, 24};
  const gidx eind[24] = {0, 1, 2, 3, 1, 4, 5, 1, 5, 2, 4, 6, 7, 5, 8, 9, 10, 11, 12, 0, 13, 13, 14, 14};
  for (int e = 0; e < 7; e++) { EQ(m.elem_id[e], eid[e]); EQ(m.etype[e], ety[e]); EQ(model_elem_index(&m, eid[e]), e); }
  for (int e = 0; e < 8; e++) EQ(m.eptr[e], eptr[e]);
  for (int k = 0; k < 24; k++) EQ(m.eind[k], eind[k]);
  const int esec[7] = {0, 0, 0, 0, 1, 1, 2};
  for (int e = 0; e < 7; e++) EQ(m.esec[e], esec[e]);
  for (int e = 0; e < 7; e++) REQ(m.sigma0[e], e == 3 ? 100.0 : 0.0);

  /* sets: case kept as first spelled, duplicates dropped, set names inside sets expanded */
  EQ(m.nnset, 5);
  SET(&m.nsets[0], "ALLN", 0, 1, 2, 3, 4);
  SET(&m.nsets[1], "BASE", 0, 3);
  SET(&m.nsets[2], "EDGE", 4, 5, 6, 7);
  SET(&m.nsets[3], "COMBO", 0, 3, 6);
  SET(&m.nsets[4], "Tip", 14);
  EQ(model_find_nset(&m, "tip"), 4);
  EQ(m.nelset, 7);
  SET(&m.elsets[0], "SKIN", 0, 1, 2);
  SET(&m.elsets[1], "CANOPY", 3);
  SET(&m.elsets[2], "LINES", 4, 5);
  SET(&m.elsets[3], "PAYLOAD", 6);
  SET(&m.elsets[4], "MEMBRANES", 0, 1, 2, 3);
  SET(&m.elsets[5], "CABLE1", 4, 5);
  SET(&m.elsets[6], "@31", 5); /* internal set for "*DLOAD 31, DRAG" */

  /* materials and sections */
  EQ(m.nmat, 2);
  EXPECT(strcmp(m.mats[0].name, "Nylon") == 0);
  REQ(m.mats[0].E, 4.32e6); REQ(m.mats[0].nu, 0.3); REQ(m.mats[0].rho, 0.6); REQ(m.mats[0].damping, 0.5);
  EQ(m.mats[0].has_elastic, 1); EQ(m.mats[0].no_compression, 1);
  EXPECT(strcmp(m.mats[1].name, "Kevlar") == 0);
  REQ(m.mats[1].E, 1e9); REQ(m.mats[1].nu, 0.25); REQ(m.mats[1].rho, 1400); REQ(m.mats[1].damping, 0);
  EQ(m.mats[1].no_compression, 0);
  EQ(m.nsec, 3);
  EQ(m.secs[0].kind, SEC_MEMBRANE); EQ(m.secs[0].elset, 4); EQ(m.secs[0].material, 0); REQ(m.secs[0].value, 1e-4);
  EQ(m.secs[1].kind, SEC_SOLID); EQ(m.secs[1].elset, 2); EQ(m.secs[1].material, 1); REQ(m.secs[1].value, 1e-6);
  EQ(m.secs[2].kind, SEC_MASS); EQ(m.secs[2].elset, 3); EQ(m.secs[2].material, -1); REQ(m.secs[2].value, 2.5);
  EQ(m.secs[0].line, 61);

  /* model-level boundary conditions, expanded per node and dof (dof 0-based) */
  EQ(m.nbc, 7);
  if (m.nbc == 7) {
    BC(&m.bcs[0], 0, 0, 0); BC(&m.bcs[1], 0, 1, 0); BC(&m.bcs[2], 0, 2, 0);
    BC(&m.bcs[3], 3, 0, 0); BC(&m.bcs[4], 3, 1, 0); BC(&m.bcs[5], 3, 2, 0);
    BC(&m.bcs[6], 6, 2, 0.25);
  }
  EQ(m.niv, 1);
  if (m.niv == 1) BC(&m.init_vel[0], 14, 2, -1.5);

  /* amplitude over two data lines */
  EQ(m.namp, 1);
  EXPECT(strcmp(m.amps[0].name, "RAMP") == 0);
  EQ(m.amps[0].n, 3);
  for (int i = 0; i < 3 && m.amps[0].n == 3; i++) { REQ(m.amps[0].t[i], 0.5 * i); REQ(m.amps[0].a[i], 0.5 * i); }
  REQ(model_amplitude(&m, 0, 0.25), 0.25);

  /* model-level solver, output, history */
  REQ(m.solver.newton_tol, 1e-8); EQ(m.solver.max_iter, 15);
  REQ(m.solver.gmres_tol, -1); EQ(m.solver.restart, -1); EQ(m.solver.max_gmres, -1); EQ(m.solver.precond, PRECOND_DEFAULT);
  EQ(m.output_freq, 10);
  EQ(m.nprint, 1);
  if (m.nprint == 1) { EQ(m.prints[0].nset, 4); EQ(m.prints[0].freq, 1); }

  /* steps */
  EQ(m.nstep, 2);
  if (m.nstep == 2) {
    const step *s = &m.steps[0];
    EQ(s->kind, STEP_DYNAMIC); EQ(s->line, 81); REQ(s->alpha, -0.1); REQ(s->dt, 1e-3); REQ(s->total, 0.5);
    EQ(s->nbc, 3);
    if (s->nbc == 3) { BC(&s->bcs[0], 13, 0, 0); BC(&s->bcs[1], 13, 1, 0); BC(&s->bcs[2], 13, 2, 0); }
    EQ(s->ncload, 1);
    if (s->ncload == 1) { EQ(s->cloads[0].node, 14); EQ(s->cloads[0].dof, 2); REQ(s->cloads[0].value, -10); EQ(s->cloads[0].amp, 0); }
    EQ(s->ndload, 4);
    if (s->ndload == 4) {
      EQ(s->dloads[0].kind, DLOAD_P); EQ(s->dloads[0].elset, 4); REQ(s->dloads[0].value, 0.5); EQ(s->dloads[0].amp, 0);
      EQ(s->dloads[1].kind, DLOAD_GRAV); EQ(s->dloads[1].elset, 2); REQ(s->dloads[1].value, 9.81);
      REQ(s->dloads[1].dir[0], 0); REQ(s->dloads[1].dir[1], 0); REQ(s->dloads[1].dir[2], -1); EQ(s->dloads[1].amp, -1);
      EQ(s->dloads[2].kind, DLOAD_DRAG); EQ(s->dloads[2].elset, 5); REQ(s->dloads[2].value, 0.2);
      REQ(s->dloads[2].dir[0], 1); REQ(s->dloads[2].dir[1], 2); REQ(s->dloads[2].dir[2], 3);
      EQ(s->dloads[3].kind, DLOAD_DRAG); EQ(s->dloads[3].elset, 6); REQ(s->dloads[3].value, 0.1);
      REQ(s->dloads[3].dir[0], 0); REQ(s->dloads[3].dir[1], 0); REQ(s->dloads[3].dir[2], 0);
    }
    REQ(s->solver.newton_tol, -1); EQ(s->solver.max_iter, -1); REQ(s->solver.gmres_tol, 1e-10);
    EQ(s->solver.restart, 50); EQ(s->solver.max_gmres, 500); EQ(s->solver.precond, PRECOND_AMG);
    EQ(s->output_freq, 5);
    EQ(s->nprint, 1);
    if (s->nprint == 1) { EQ(s->prints[0].nset, 2); EQ(s->prints[0].freq, 2); }
    solver_opts o = model_solver_opts(&m, 0);
    REQ(o.newton_tol, 1e-8); EQ(o.max_iter, 15); REQ(o.gmres_tol, 1e-10); EQ(o.precond, PRECOND_AMG);
    EQ(s->solver.forcing, FORCING_DEFAULT); EQ(o.forcing, FORCING_EW);   /* the defaults */
    EQ(s->solver.predictor, PREDICT_DEFAULT); EQ(o.predictor, PREDICT_NEWMARK);
    EQ(o.product, PRODUCT_DEFAULT); EQ(product_resolve(o.product, o.precond), PRODUCT_ASSEMBLED);
    EQ(s->solver.globalization, GLOB_DEFAULT); EQ(o.globalization, GLOB_LM);
    EQ(s->solver.tangent, TANGENT_DEFAULT); EQ(o.tangent, TANGENT_AUTO);
    EQ(s->solver.mass, MASS_DEFAULT); EQ(o.mass, MASS_LUMPED);
    EQ(product_resolve(PRODUCT_DEFAULT, PRECOND_JACOBI), PRODUCT_EBE);   /* the study's method */
    EQ(product_resolve(PRODUCT_EBE, PRECOND_BJACOBI), PRODUCT_EBE);

    s = &m.steps[1];
    EQ(s->kind, STEP_STATIC); REQ(s->alpha, 0); REQ(s->dt, 0.1); REQ(s->total, 1);
    EQ(s->ncload, 0); EQ(s->ndload, 0); EQ(s->output_freq, 0); EQ(s->nprint, 0);
    REQ(s->solver.newton_tol, -1); EQ(s->solver.max_iter, -1); REQ(s->solver.gmres_tol, -1);
    EQ(s->solver.restart, -1); EQ(s->solver.max_gmres, -1); EQ(s->solver.precond, PRECOND_JACOBI);
    EQ(s->solver.forcing, FORCING_EW);
    {
      solver_opts o1 = model_solver_opts(&m, 1);   /* the step's line over the model's */
      EQ(o1.forcing, FORCING_EW); EQ(o1.precond, PRECOND_JACOBI); REQ(o1.newton_tol, 1e-8);
      EQ(o1.predictor, PREDICT_TAYLOR);
      EQ(o1.product, PRODUCT_ASSEMBLED); EQ(product_resolve(o1.product, o1.precond), PRODUCT_ASSEMBLED);
      EQ(o1.globalization, GLOB_BACKTRACK);
      EQ(o1.tangent, TANGENT_KEPT);
      EQ(o1.mass, MASS_CONSISTENT);
    }
    EQ(s->nbc, 3);
    if (s->nbc == 3) { BC(&s->bcs[0], 14, 0, 0); BC(&s->bcs[1], 14, 1, 0); BC(&s->bcs[2], 14, 2, 0); }
  }
  model_destroy(&m);
  EQ(m.nnode, 0);
  return fails ? 1 : 0;
}

/* hht.h: the HHT-alpha algebra on system-mode arrays, shared by the time loop and its
 * tests (so the tests exercise exactly the formulas the driver uses). */
#ifndef PARASOL_HHT_H
#define PARASOL_HHT_H

#include "types.h"

typedef struct {
  real alpha, beta, gamma, dt;
  real ca;   /* da1/du1 = 1/(beta dt^2) */
  real cv;   /* dv1/du1 = gamma/(beta dt) */
} hht_params;

/* Eisenstat-Walker forcing term of Newton iteration k (choice 2, gamma 0.9, alpha 2):
 * 0.1 at k = 0, else 0.9 (rn / rn_prev)^2, safeguarded by 0.9 eta_prev^2 when that exceeds
 * 0.1, capped at 0.1, never below floor (GMRES TOL). When the residual is already well inside
 * Newton's tolerance (rn <= rn_conv; newton() passes NEWTON TOL ref) the solve only feeds
 * the correction test, so a half-step is enough: eta >= 0.5 (docs/THEORY.md). */
real hht_ew_forcing(int k, real rn, real rn_prev, real eta_prev, real floor, real rn_conv);

/* alpha in [-1/3, 0]: beta = (1-alpha)^2/4, gamma = (1-2 alpha)/2. */
hht_params hht_params_make(real alpha, real dt);
/* First Newton iterate u1 (fixed dofs: fixval). newmark = 1: the Newmark predictor
 * u1 = u0 + dt v0 + dt^2 (1/2 - beta) a0, whose kinematics give a1 = 0; newmark = 0: the
 * constant-acceleration Taylor predictor u1 = u0 + dt v0 + dt^2/2 a0 (a1 = a0, the study's). */
void hht_predict(const hht_params *p, int newmark, lidx n, const real *u0, const real *v0,
                 const real *a0, const unsigned char *fixed, const real *fixval, real *u1);
/* a1, v1 from u1 (Newmark relations). */
void hht_kinematics(const hht_params *p, lidx n, const real *u0, const real *v0, const real *a0,
                    const real *u1, real *v1, real *a1);
/* G = F - (1+alpha) P + M a1 + (1+alpha) C v1 - alpha (C v0 + Q0); F holds
 * (1+alpha) Q_elem(u1, v1); fixed dofs get 0. */
void hht_residual(const hht_params *p, lidx n, const real *F, const real *P, const real *M,
                  const real *C, const real *a1, const real *v1, const real *v0, const real *Q0,
                  const unsigned char *fixed, real *G);
/* Diagonal (nodal) part of K_eff: M ca + (1+alpha) cv C. */
void hht_nodal_diagonal(const hht_params *p, lidx n, const real *M, const real *C, real *Dg);

/* Automatic increments (docs/THEORY.md "Automatic increments").
 * Local error of the increment (Zienkiewicz-Xie): e = dt^2 (beta - 1/6) (a1 - a0), the
 * difference between the Newmark displacement and a third-order Taylor one. Returns the
 * local sum of e_i^2 over the dofs that are not fixed (the caller reduces over ranks). */
real hht_local_error2(const hht_params *p, lidx n, const real *a0, const real *a1, const unsigned char *fixed);
/* The increment's error ratio r = |e| / (tol max(|u1 - u0|, floor)) and the factor of the next
 * increment: f = 0.9 r^(-1/3), within [HHT_DT_SHRINK, HHT_DT_GROW], at most 1 after an
 * increment whose Newton needed more than half of MAX ITER (max_iter) or that was cut back, and
 * at most target / newton_its (not below HHT_DT_SHRINK) after one that needed more than
 * target iterations (target 0: no such bound). r > 1 rejects the increment (the caller
 * retries with dt f). r = 0 gives HHT_DT_GROW. */
/* An increment whose converged displacement exceeds HHT_ABSURD times the model's size (its
 * reference bounding-box diagonal) fails as absurd (docs/THEORY.md). */
#define HHT_ABSURD 1000.0
#define HHT_ABSURD_TEXT "1000"
/* A closed pressure-loaded surface whose oriented enclosed volume falls below -HHT_INSIDE_OUT
 * A0^{3/2} (A0 its reference area) has turned inside out: absurd too (docs/THEORY.md). */
#define HHT_INSIDE_OUT 1e-3
/* ... or, where the step's pressure inflates it, whose area falls below HHT_COLLAPSED A0 has
 * collapsed (a bag that its load blows up drawn into a needle, of zero volume: absurd too; the
 * inflating airbag keeps 0.958 A0). */
#define HHT_COLLAPSED 0.1
#define HHT_DT_GROW 2.0
#define HHT_DT_SHRINK 0.25
real hht_dt_factor(real r, int newton_its, int max_iter, int target, int cut);

#endif

/* kernel.h: the element kernels — pure functions on element-local arrays.
 *
 * No MPI, no OpenMP pragmas, no allocation, no printing, no globals. Every array is
 * element-local, node-major: X[3*a + i] is coordinate i of element node a (reference
 * configuration), u the displacement, v the velocity. A kernel returns KERN_OK or a reason.
 *
 * Sign conventions (the driver relies on them):
 *   - r      internal force vector R(u) (the element's resisting force; equilibrium is R = P).
 *   - K      tangent: K = dR/du (material + geometric), row-major, (3n)x(3n).
 *   - f      external force P; Kl = -dP/du "load stiffness", so K_T = K + Kl.
 *   - Cd     -dP/dv for velocity-dependent loads (drag): enters K_eff like damping.
 */
#ifndef PARASOL_KERNEL_H
#define PARASOL_KERNEL_H

#include "types.h"

/* Element types, in the order blocks are stored and reported. The membranes come first
 * (0 .. ELEM_NMEMB-1: the balance model's wrinkling classes are ELEM_NTYPES + type). */
enum { ELEM_M3D3 = 0, ELEM_M3D4, ELEM_M3D9, ELEM_M3D6, ELEM_M3D8, ELEM_T3D2, ELEM_MASS, ELEM_NTYPES };
#define ELEM_NMEMB 5
/* 1 for a membrane type (M3D3, M3D4, M3D6, M3D8, M3D9), else 0 */
static inline int kernel_is_membrane(int type) { return type >= 0 && type < ELEM_NMEMB; }
/* The type's code in what parasol writes (the frames' element_type, the checkpoint's
 * fingerprint): 0 M3D3, 1 M3D4, 2 M3D9, 3 T3D2, 4 MASS as before M3D6 and M3D8 existed, then
 * 5 M3D6, 6 M3D8, so files and the filters built on them keep their meaning; -1 if unknown. */
static inline int kernel_type_code(int type)
{
  static const int code[ELEM_NTYPES] = {[ELEM_M3D3] = 0, [ELEM_M3D4] = 1, [ELEM_M3D9] = 2,
                                        [ELEM_T3D2] = 3, [ELEM_MASS] = 4, [ELEM_M3D6] = 5,
                                        [ELEM_M3D8] = 6};
  return type >= 0 && type < ELEM_NTYPES ? code[type] : -1;
}

/* Reasons (not errors: the time loop reacts to them). */
enum {
  KERN_OK = 0,
  KERN_INVERTED = 1,   /* non-positive reference Jacobian or zero reference length */
  KERN_NONFINITE = 2   /* NaN/Inf met in the input state */
};

/* Wrinkling state per Gauss point (stored as unsigned char). */
enum { WRINKLE_TAUT = 0, WRINKLE_WRINKLED = 1, WRINKLE_SLACK = 2 };

/* x86-64 (GCC): an AVX2 clone of a hot function beside the baseline one, picked at load time
 * (ifunc). The "avx2" target has no FMA, so no multiply-add is contracted: both clones do the
 * same operations in the same order and give the same bits (histories compared with cmp). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(PARASOL_NO_CLONES)
#define PS_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PS_CLONES
#endif

#define KERN_MAX_NODES 9
#define KERN_MAX_GP 9
#define KERN_MAX_DOF 27

int kernel_nnode(int type);       /* 3, 4, 9, 6, 8, 2, 1 */
int kernel_ngauss(int type);      /* membranes: 1, 4, 9, 6, 9; others 0 */
const char *kernel_name(int type);/* "M3D3", ... */
int kernel_type_from_name(const char *abaqus_name); /* -1 if unknown (case-insensitive) */
/* v / |v| without under- or overflow for any finite v != 0 (KERN_OK); zero or not finite:
 * out = 0, KERN_NONFINITE */
int kernel_unit_vector(const real v[3], real out[3]);

/* ---- membranes (M3D3, M3D4, M3D6, M3D8, M3D9), total Lagrangian SVK plane stress ---- */
typedef struct {
  real E, nu;       /* isotropic elasticity */
  real t;           /* reference thickness */
  real rho;         /* mass density (mass per volume) */
  int wrinkle;      /* 1: tension-field wrinkling model (*NO COMPRESSION) */
  real beta;        /* Kelvin-Voigt damping time (*DAMPING, BETA=): S_d = beta D_el dE/dt, 0: none */
  real hourglass;   /* hourglass damping rate (*DAMPING, HOURGLASS=) [1/s], 0: none (M3D4 only) */
} membrane_sec;

/* The element's nodal velocities v[3n] and dv/du = cv (the integrator's gamma/(beta dt), 0 in
 * a force-only pass), for the damping stress of a section with beta > 0. */
typedef struct { const real *v; real cv; } kern_rate;

/* Internal force and (optionally) tangent of one membrane element.
 *   type     ELEM_M3D3 | ELEM_M3D4 | ELEM_M3D9 | ELEM_M3D6 | ELEM_M3D8
 *   X[3n], u[3n]   reference coordinates, displacement
 *   sigma0   isotropic prestress (2nd Piola-Kirchhoff, added to S), 0 for none
 *   r[3n]    out: internal force
 *   K[(3n)^2] out: tangent dR/du, row-major (NULL: skip)
 *   wstate[ngp] out: wrinkle state per Gauss point (NULL: skip; untouched if wrinkle is off) */
int membrane_force_elem(int type, const real *X, const real *u, const membrane_sec *s,
                        real sigma0, real *r, real *K, unsigned char *wstate);

/* The same from the element's reference geometry, computed once (the reference does not
 * change): membrane_geom_size(type) reals per element (0 for a type that is not a membrane),
 * filled by membrane_geom_elem (KERN_OK, KERN_INVERTED for a degenerate reference — the
 * evaluation then returns it too — or KERN_NONFINITE). Same bits as membrane_force_elem. */
int membrane_geom_size(int type);
int membrane_geom_elem(int type, const real *X, real *geo);
int membrane_force_elem_geo(int type, const real *geo, const real *u, const membrane_sec *s,
                            real sigma0, real *r, real *K, unsigned char *wstate);
/* The same with the damping stress of s->beta > 0 (Kelvin-Voigt, docs/THEORY.md): at each
 * Gauss point S += beta D_el dE/dt with dE/dt from F and rt->v, in every wrinkling state,
 * and the tangent adds rt->cv beta D_el (the term of dB/du acting on v, O(|grad v| / cv),
 * is left out). rt NULL or s->beta == 0: membrane_force_elem_geo's bits. */
int membrane_force_elem_rate(int type, const real *geo, const real *u, const kern_rate *rt,
                             const membrane_sec *s, real sigma0, real *r, real *K,
                             unsigned char *wstate);

/* Green-Lagrange strain and 2nd P-K stress (membrane stress times 1, i.e. per unit
 * reference thickness NOT multiplied by t) at each Gauss point, in the local frame
 * (components 11, 22, 12; strain as tensor component E12, not engineering shear).
 *   Eg[3*ngp], Sg[3*ngp] out (either may be NULL); wstate[ngp] out (may be NULL)
 *   principal[2*ngp] out: principal values of S (major, minor) (may be NULL) */
int membrane_stress_elem(int type, const real *X, const real *u, const membrane_sec *s,
                         real sigma0, real *Eg, real *Sg, real *principal,
                         unsigned char *wstate);

/* Reference area of a membrane element (sum over Gauss points of detJ * w). */
real membrane_area_elem(int type, const real *X);

/* Hourglass damping of the M3D4 (*DAMPING, HOURGLASS=; docs/THEORY.md): the one pattern of
 * nodal values of a 4-node quad that no field linear in its reference plane has. g is the
 * unit vector Gamma = (1, -1, 1, -1) minus its projection on (1, x, y) at the four nodes (x,
 * y in the element's mean plane): g . w = 0 for every linear w, so translations, rotations
 * about the normal and uniform strain rates are not damped. KERN_OK, or KERN_INVERTED for a
 * degenerate reference (no plane, nodes on a line). */
int membrane_hourglass_mode(const real *X, real g[4]);
/* With s = sqrt(c) g (c the element's coefficient, h m_e): r += s (s . v_k) for each component
 * k of the nodal velocities v (12 values); with K, K += cv s s^T in each component's rows
 * (row-major 12 x 12; cv = dv/du of the time integration). */
void membrane_hourglass_force(const real s[4], const real *v, real cv, real *r, real *K);

/* ---- cable (T3D2) ---- */
typedef struct {
  real E, A;        /* modulus, reference cross-section area */
  real rho;         /* mass density */
  int tension_only; /* 1: slack when the Green strain is negative (*NO COMPRESSION) */
  real beta;        /* Kelvin-Voigt damping time (*DAMPING, BETA=), 0: none */
} cable_sec;

/* X[6], u[6]; r[6] internal force; K[36] tangent (NULL: skip); *slack out 0/1 (NULL: skip).
 * Force N = E A Eg (l/L) along the current chord, Eg = (l^2 - L^2)/(2 L^2). */
int cable_force_elem(const real *X, const real *u, const cable_sec *s, real *r, real *K,
                     int *slack);
/* The same with the damping force of s->beta > 0: N_d = E A beta (dEg/dt) l/L, taut or slack,
 * dEg/dt = d.(v2 - v1)/L^2; tangent adds rt->cv (E A beta / L^3) d (x) d and N_d I.
 * rt NULL or s->beta == 0: cable_force_elem's bits. */
int cable_force_elem_rate(const real *X, const real *u, const kern_rate *rt, const cable_sec *s,
                          real *r, real *K, int *slack);

/* ---- mass ---- */
/* Lumped (row-sum) nodal masses m[n] of an element. For MASS elements *mass is the
 * point mass; for membranes rho*t*area, for cables rho*A*L, shared with the consistent
 * matrix's row sums. section_value: thickness (membrane), area (cable), mass (MASS). */
int mass_lumped_elem(int type, const real *X, real rho, real section_value, real *m);
/* Consistent scalar mass matrix mc[n*n] (the same block for each of the 3 directions). */
int mass_consistent_elem(int type, const real *X, real rho, real section_value, real *mc);

/* ---- loads ---- */
/* Follower pressure on a membrane: f = -p * n da integrated over the CURRENT surface,
 * n the normal by the node order (right hand: (x,1 x x,2)). Positive p acts against
 * the normal (Abaqus). f[3n] out; Kl[(3n)^2] out = -df/du (NULL: skip), not symmetric. */
int pressure_force_elem(int type, const real *X, const real *u, real p, real *f, real *Kl);
/* The same for an element whose reference is known not to be degenerate (membrane_geom_elem
 * returned KERN_OK for it): the check is skipped; same bits. */
int pressure_force_elem_valid(int type, const real *X, const real *u, real p, real *f, real *Kl);
/* The element's share of the volume a closed surface of such elements encloses, at X + u (u
 * NULL: the reference), taken about the point c: -(1/3) of the integral of (x - c).n da with n
 * the node-order normal, so that a positive pressure does work p dV. Exact for each type's
 * own interpolation (pressure.c); 0 for a type that is not a membrane. *area (NULL: skip):
 * the element's area there, on the same Gauss rule. */
real pressure_volume_elem(int type, const real *X, const real *u, const real c[3], real *area);

/* Gravity: f[3n] = m_a * g (per node, from the lumped masses m[n]). */
void gravity_force_elem(int nnode, const real *m, const real g[3], real *f);

/* Line drag on a cable: f = -c (v - v_air) per unit REFERENCE length, lumped half to
 * each node. X[6], v[6]; f[6] out; Cd[36] out = -df/dv (NULL: skip). */
int drag_force_elem(const real *X, const real *v, real c, const real vair[3], real *f,
                    real *Cd);

/* ---- additions (kernels/shape.c, wrinkle.c, membrane.c): helpers the kernels share ---- */
/* Shape functions and their parametric derivatives at the Gauss points of a membrane type.
 * N, dNxi, dNeta are [ng][nn] row-major (Gauss point major); w[ng] the weights.
 * Parametric domain: T3/T6 the unit triangle (xi, eta >= 0, xi + eta <= 1; weights sum to
 * 1/2), Q4/Q8/Q9 the square [-1,1]^2. Gauss points, Q4: (-,-),(+,-),(-,+),(+,+); Q8, Q9: 3x3,
 * xi fastest; T6: the 6-point degree-4 rule (shape.c). */
typedef struct {
  int nn, ng;
  const real *N, *dNxi, *dNeta, *w;
  const real *xi, *eta;   /* the points themselves, [ng] */
} kernel_rule;
/* for_mass = 1: the rule used by the consistent mass (T3: 3 points; the others as stiffness).
 * NULL for a type that is not a membrane. */
const kernel_rule *kernel_rule_of(int type, int for_mass);
/* Shape functions at any (xi, eta) of a membrane type: N[nn], dNxi[nn], dNeta[nn]. */
void kernel_shape_at(int type, real xi, real eta, real *N, real *dNxi, real *dNeta);
/* Reference geometry of one membrane element, scale-free (coordinates taken relative to
 * node 1 over their largest difference). X[3n]. KERN_OK, or KERN_INVERTED with *where:
 * 0 the element has no area (its mean normal g1 x g2 vanishes), g > 0 the Jacobian along
 * that normal is not positive at Gauss point g (folded, or tiny against the element's
 * size: 1e-8 of its longest node distance squared), -a it is negative at node a (a
 * re-entrant corner). Not a membrane: KERN_OK. */
int kernel_jacobian_check_elem(int type, const real *X, int *where);

/* Plane-stress SVK law with optional tension-field wrinkling at one Gauss point.
 *   Ev[3] = (E11, E22, 2 E12) Green-Lagrange strain (engineering shear), local frame
 *   out S[3] = (S11, S22, S12) 2nd P-K stress (per unit thickness), Dt[9] = dS/dEv row-major
 *   (NULL: skip). Returns WRINKLE_TAUT | WRINKLE_WRINKLED | WRINKLE_SLACK (always TAUT when
 *   wrinkle == 0). Slack: no stress, and WRINKLE_SLACK_ETA times the elastic stiffness as Dt
 *   (a regularization of Newton's tangent, not dS/dEv). */
#define WRINKLE_SLACK_ETA 1e-6
int wrinkle_stress_point(const real Ev[3], real Emod, real nu, real sigma0, int wrinkle,
                         real S[3], real *Dt);

/* Straightforward twin of membrane_force_elem (explicit B matrix, shape functions evaluated
 * from their formulas, full loops): tests compare the two to round-off. */
int membrane_force_elem_ref(int type, const real *X, const real *u, const membrane_sec *s,
                            real sigma0, real *r, real *K, unsigned char *wstate);

#endif

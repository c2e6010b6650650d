/* balance.h: element -> rank partitioning strategies, element cost models, node owners
 * and partition quality (DESIGN §6). Works on the global model (rank 0). METIS idx_t
 * appears only inside balance/. */
#ifndef PARASOL_BALANCE_H
#define PARASOL_BALANCE_H

#include <stdio.h>
#include "model.h"
#include "kernel.h"

/* Element cost model: predicted cost per type, ns per element (`parasol calibrate`: one
 * Newton iteration's element phase, see calibrate_weights in src/calibrate.h; the built-in table: the kernels
 * alone), with a separate figure for membranes with wrinkling on. Only ratios matter. */
typedef struct {
  double cost[ELEM_NTYPES];
  double cost_wrinkle[ELEM_NMEMB];   /* each membrane type (by ELEM_*) with *NO COMPRESSION */
  char source[128];         /* "built-in defaults" or the weights file path */
  /* What calibrate_weights measured besides the weights, 0 where not measured (defaults,
   * a file read back): written as comments, never read. Index: the cost class, ELEM_* or
   * ELEM_NTYPES + membrane type for the wrinkling figure (the file's order). */
  double kernel[ELEM_NTYPES + ELEM_NMEMB];     /* the kernel alone on one element, ns */
  double assemble[ELEM_NTYPES + ELEM_NMEMB];   /* of the weight, the local block assembly, ns */
  double force_only[ELEM_NTYPES + ELEM_NMEMB]; /* a force-only pass (no matrices, no assembly), ns */
  double cable_drag;                  /* the T3D2 weight for cables with air drag, ns */
} balance_weights;

void balance_weights_default(balance_weights *w);
/* Read a weights file (format in docs/INPUT.md); path NULL: ~/.cache/parasol/weights.
 * Returns 0, or PS_EINPUT with a message (missing file is an error only if path given). */
int balance_weights_read(const char *path, balance_weights *w);
int balance_weights_write(const char *path, const balance_weights *w);

/* Predicted cost of element e. */
double balance_elem_cost(const model *m, const balance_weights *w, gidx e);

/* Partition: part[e] in [0, nparts) for every element. strategy by name (see
 * balance_strategy_names). Deterministic (fixed seed). nparts > nelem is an error. */
int balance_partition(const model *m, const char *strategy, int nparts,
                      const balance_weights *w, int *part);
/* NULL-terminated list of strategy names in table order. */
const char *const *balance_strategy_names(void);
/* What the last balance_partition call had to decide for the user ("" if nothing): a
 * fallback (multi -> weighted, a constraint dropped) or a repaired empty part. Print it. */
const char *balance_note(void);

/* A k-way partition of a graph that is not the model's (the coarse space groups a rank's
 * owned nodes into aggregates, src/coarse.c): n vertices, CSR xadj[n+1], adj (no self loops,
 * no repeats), unit weights, METIS's k-way with the given seed, so the same graph gives the
 * same part[n] in [0, nparts) every run. Returns 0 or PS_EINTERNAL with a message. */
int balance_graph_parts(lidx n, const gidx *xadj, const lidx *adj, int nparts, int seed,
                        int *part);

/* Node owners: among the ranks whose elements touch the node, chosen to balance owned-node
 * counts (deterministic). Nodes touched by no element go to the least loaded rank.
 * owner[nnode] out. decomp.c and the quality report both use this. */
void balance_node_owners(const model *m, const int *part, int nparts, int *owner);

typedef struct {
  int nparts;
  double cost_imbalance;      /* max/avg of predicted cost per part */
  double count_imbalance;     /* max/avg of element count per part */
  double node_imbalance;      /* max/avg of owned nodes */
  long long edge_cut;         /* dual-graph edges (shared node => edge) cut, unweighted */
  double weighted_edge_cut;   /* same, edges weighted by (cost_a + cost_b)/2 */
  int max_neighbors;
  long long bytes_per_exchange; /* max over ranks of bytes one localize sends+receives */
  long long max_counts[ELEM_NTYPES]; /* per-type counts on the most loaded (by cost) rank */
  int max_rank;
  double *part_cost;          /* per part predicted cost (nparts), owned by the struct */
  long long *part_elems, *part_owned, *part_ghost; /* per part */
  int *part_neighbors;
} balance_quality;

int balance_quality_compute(const model *m, const int *part, int nparts,
                            const balance_weights *w, balance_quality *q);
void balance_quality_destroy(balance_quality *q);

/* Lower bound on cost_imbalance that any partition into nparts can reach with these
 * elements: some part must hold ceil(count/nparts) elements of each cost class. */
double balance_cost_bound(const model *m, const balance_weights *w, int nparts);

/* `parasol partition`: for every strategy in `strategies` ("all" or "a,b,c") and every part
 * count parts[0..nparts_list), partition, measure and print one row. csv = 0: a table with
 * a header on the model and cost model, notes (fallbacks, skipped strategies) below it, and
 * the per-rank table when exactly one strategy and one part count are given. csv = 1: the
 * header line
 *   strategy,parts,cost_imbalance,count_imbalance,node_imbalance,edge_cut,max_neighbors,
 *   bytes_per_exchange,weighted_edge_cut,cost_bound,max_rank,max_M3D3,max_M3D4,max_M3D9,
 *   max_M3D6,max_M3D8,max_T3D2,max_MASS,max_owned,max_ghost,total_ghost,seconds,note
 * then one row per (strategy, parts); skipped rows are said on stderr. Costs are predicted
 * with w (NULL: built-in defaults). Returns 0, or PS_EINPUT (unknown strategy, bad list). */
int balance_report(const model *m, const int *parts, int nparts_list, const char *strategies,
                   int csv, const balance_weights *w, FILE *out);
/* Per-rank table of one partition: counts per type, predicted cost and share, owned and
 * ghost nodes, neighbours (for `parasol run`'s header and the report above). */
void balance_report_ranks(const model *m, const int *part, int nparts,
                          const balance_weights *w, FILE *out);

#endif

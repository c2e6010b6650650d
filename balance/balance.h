/* balance.h: element -> rank partitioning strategies, element cost models, node owners
 * and partition quality (DESIGN §6). Works on the global model (rank 0). METIS idx_t
 * appears only inside balance/. */
#ifndef PARASOL_BALANCE_H
#define PARASOL_BALANCE_H

#include <stdio.h>
#include "../src/model.h"
#include "../kernels/kernel.h"

/* Element cost model: predicted cost (ns per force+tangent evaluation) per type, with a
 * separate figure for membranes with wrinkling on. */
typedef struct {
  double cost[ELEM_NTYPES];
  double cost_wrinkle[3];   /* M3D3, M3D4, M3D9 with *NO COMPRESSION */
  char source[128];         /* "built-in defaults" or the weights file path */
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

#endif

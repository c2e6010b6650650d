/* refine.c: cost rebalancing of a partition along the dual graph — path moves of coarse
 * elements (with room made by shedding lighter ones), then greedy single moves. */
#include "internal.h"
#include "error.h"

#include <stdlib.h>

#define REFINE_MAX_PASSES 64
#define REFINE_MAX_ROUNDS 4  /* path moves + greedy passes, repeated while either moves */
#define REFINE_SHED_PASSES 64
#define REFINE_TOL 5e-3      /* parts within 0.5 % of the mean are left alone: chasing the
                                last 0.5 % with cables shreds the cut */
#define REFINE_ROOM_TOL 1e-2 /* room is made (lighter elements shed) only for a part more
                                than 1 % over the mean: it costs cut edges */

typedef struct { int a, b; gidx e; } refine_hop;   /* element e of part a borders part b */

/* State of one refinement: the partition and, per part, its cost and element count. */
typedef struct {
  const model *m;
  const idx_t *xadj, *adjncy;
  int nparts, *part;
  double *cost;
  gidx *count;
  const double *ce;   /* ce[e]: predicted cost of element e */
  const int *cls;     /* cls[e]: its cost class (balance_elem_costclass) */
  double avg;
  /* scratch */
  int *prev, *queue;
  gidx *via, *hptr, *pptr, *pcur, *plist, *undo_e;
  int *undo_from;
  refine_hop *hop, *hop2;   /* hop2: the radix sort's scratch, hcap entries too */
  size_t hcap;
} refine_ctx;

static void refine_move(refine_ctx *c, gidx e, int to)
{
  int from = c->part[e];
  c->part[e] = to;
  c->cost[from] -= c->ce[e]; c->cost[to] += c->ce[e];
  c->count[from]--; c->count[to]++;
}

/* Elements of each part, in index order: plist[pptr[r] .. pptr[r+1]). */
static void refine_part_lists(refine_ctx *c)
{
  gidx ne = c->m->nelem;
  for (int r = 0; r <= c->nparts; r++) c->pptr[r] = 0;
  for (gidx e = 0; e < ne; e++) c->pptr[c->part[e] + 1]++;
  for (int r = 0; r < c->nparts; r++) c->pptr[r + 1] += c->pptr[r];
  for (int r = 0; r < c->nparts; r++) c->pcur[r] = c->pptr[r];
  for (gidx e = 0; e < ne; e++) c->plist[c->pcur[c->part[e]]++] = e;
}

/* Make room on part b: move elements lighter than ck from b to a neighbouring part q (never
 * p, never b) that stays <= lim, until b has shed at least `need`. Boundary elements only,
 * so a cable line is peeled from the end that touches q; q is the part holding most of e's
 * neighbours (then the lighter, then the lower index), and the moves that cut no more
 * dual-graph edges than they heal go first, then those that add at most 1, 2, 4, 8, then
 * any (a hub element's clique is costly to split). All or nothing: when b cannot shed
 * `need`, every move is undone. Uses the part lists of refine_part_lists (b only loses
 * elements, so they stay valid). */
static int refine_make_room(refine_ctx *c, int b, int p, double need, double ck, double lim)
{
  static const long tiers[] = {0, 1, 2, 4, 8, 1L << 40};
  double shed = 0;
  gidx nundo = 0;
  for (int tier = 0; tier < (int)(sizeof tiers / sizeof tiers[0]) && shed < need; tier++)
    for (int pass = 0; pass < REFINE_SHED_PASSES && shed < need; pass++) {
      gidx moved = 0;
      for (gidx i = c->pptr[b]; i < c->pptr[b + 1] && shed < need; i++) {
        gidx e = c->plist[i];
        if (c->part[e] != b || c->ce[e] >= ck || c->count[b] <= 1) continue;
        int q = -1;
        long nq = 0, nb = 0;
        for (idx_t j = c->xadj[e]; j < c->xadj[e + 1]; j++) {
          int r = c->part[c->adjncy[j]];
          if (r == b) { nb++; continue; }
          if (r == p || c->cost[r] + c->ce[e] > lim) continue;
          long nr = 0;
          for (idx_t i2 = c->xadj[e]; i2 < c->xadj[e + 1]; i2++) nr += c->part[c->adjncy[i2]] == r;
          if (q < 0 || nr > nq || (nr == nq && (c->cost[r] < c->cost[q] || (c->cost[r] == c->cost[q] && r < q)))) {
            q = r; nq = nr;
          }
        }
        if (q < 0 || nb - nq > tiers[tier]) continue;
        refine_move(c, e, q);
        c->undo_e[nundo] = e; c->undo_from[nundo++] = b;
        shed += c->ce[e];
        moved++;
      }
      if (!moved) break;
    }
  if (shed >= need) return 1;
  while (nundo > 0) { nundo--; refine_move(c, c->undo_e[nundo], c->undo_from[nundo]); }
  return 0;
}

/* Sort the hops by part a, then part b, then element e: they are made in increasing e,
 * so two stable counting sorts, by b and then by a, give that order in O(nh + nparts); a
 * comparison sort per path move would take most of the refinement's time at 128 parts
 * (hptr: scratch). */
static void refine_sort_hops(refine_ctx *c, size_t nh)
{
  gidx *cnt = c->hptr;
  const int np = c->nparts;
  for (int r = 0; r <= np; r++) cnt[r] = 0;
  for (size_t i = 0; i < nh; i++) cnt[c->hop[i].b + 1]++;
  for (int r = 0; r < np; r++) cnt[r + 1] += cnt[r];
  for (size_t i = 0; i < nh; i++) c->hop2[cnt[c->hop[i].b]++] = c->hop[i];
  for (int r = 0; r <= np; r++) cnt[r] = 0;
  for (size_t i = 0; i < nh; i++) cnt[c->hop2[i].a + 1]++;
  for (int r = 0; r < np; r++) cnt[r + 1] += cnt[r];
  for (size_t i = 0; i < nh; i++) c->hop[cnt[c->hop2[i].a]++] = c->hop2[i];
}

/* Try to take one element of class k (cost ck) off part p by a path move: breadth-first
 * search over the part graph whose hops are class-k elements of part a bordering part b;
 * shift one class-k element along each hop p -> ... -> t, so the parts in between keep their
 * cost, p loses ck and t gains it. The target t is the nearest part that stays <= lim with
 * the extra element; failing that, and only while p is more than REFINE_ROOM_TOL over the
 * mean, the nearest that can shed lighter elements to its other neighbours to make that
 * room (refine_make_room: 16 Q9 + 230 cables sitting at the mean beside a part of 18 Q9).
 * lim runs up a ladder (the tolerance band, then 1, 2, 4 … 32 % over the mean, then just
 * under cost[p], where t is the lightest reachable part), so the heaviest part always
 * falls and no other part rises to its old cost: the sorted part costs fall and the
 * iterations end. Returns 1 when it moved. */
static int refine_path_class(refine_ctx *c, int p, int k, double ck)
{
  gidx ne = c->m->nelem;
  int nparts = c->nparts, *part = c->part;
  size_t nh = 0;
  for (gidx e = 0; e < ne; e++) {
    if (c->cls[e] != k) continue;
    for (idx_t j = c->xadj[e]; j < c->xadj[e + 1]; j++) {
      int b = part[c->adjncy[j]];
      if (b == part[e]) continue;
      if (nh == c->hcap) {
        c->hcap *= 2;
        c->hop = ps_realloc(c->hop, c->hcap * sizeof *c->hop);
        c->hop2 = ps_realloc(c->hop2, c->hcap * sizeof *c->hop2);
      }
      c->hop[nh++] = (refine_hop){part[e], b, e};
    }
  }
  refine_sort_hops(c, nh);
  gidx *hptr = c->hptr;
  for (int r = 0; r <= nparts; r++) hptr[r] = 0;
  for (size_t i = 0; i < nh; i++) hptr[c->hop[i].a + 1]++;
  for (int r = 0; r < nparts; r++) hptr[r + 1] += hptr[r];
  int *prev = c->prev, *queue = c->queue;
  for (int r = 0; r < nparts; r++) prev[r] = -2;
  int head = 0, tail = 0;
  prev[p] = -1;
  queue[tail++] = p;
  while (head < tail) {   /* the whole reachable set, nearest first */
    int a = queue[head++];
    for (gidx i = hptr[a]; i < hptr[a + 1]; i++) {
      int b = c->hop[i].b;
      if (prev[b] != -2) continue;
      prev[b] = a; c->via[b] = c->hop[i].e;
      queue[tail++] = b;
    }
  }
  if (tail == 1) return 0;
  int lists = 0;
  static const double ladder[] = {REFINE_TOL, 0.01, 0.02, 0.04, 0.08, 0.16, 0.32};
  int nl = (int)(sizeof ladder / sizeof ladder[0]);
  for (int l = 0; l <= nl; l++) {
    double lim = l < nl ? c->avg * (1 + ladder[l]) : c->cost[p] * (1 - 1e-12);
    if (l < nl && lim >= c->cost[p]) continue;
    int t = -1;
    for (int i = 1; i < tail && t < 0; i++)
      if (c->cost[queue[i]] + ck <= lim) t = queue[i];
    for (int i = 1; i < tail && t < 0 && c->cost[p] > c->avg * (1 + REFINE_ROOM_TOL); i++) {
      int b = queue[i];
      if (!lists) { refine_part_lists(c); lists = 1; }
      if (refine_make_room(c, b, p, c->cost[b] + ck - lim, ck, lim)) t = b;
    }
    if (t < 0) continue;
    for (int b = t; b != p; b = prev[b]) refine_move(c, c->via[b], b);
    return 1;
  }
  return 0;
}

/* Path moves: when the heaviest part p borders only parts that are nearly as heavy (17 and
 * 18 Q9 side by side at 128 parts), no single move helps. Repeats while the heaviest part
 * is over the tolerance band and some class on its boundary (heaviest first) can leave it
 * by refine_path_class. Deterministic: hops, BFS and sheds go in (part, part, element)
 * order. Returns the number of path moves. */
static long refine_paths(refine_ctx *c, double hi)
{
  gidx ne = c->m->nelem;
  int nparts = c->nparts;
  long moves = 0;
  for (int iter = 0; iter < 4 * nparts + 100; iter++) {
    int p = 0;
    for (int r = 1; r < nparts; r++) if (c->cost[r] > c->cost[p]) p = r;
    if (c->cost[p] <= hi || c->count[p] <= 1) break;
    int k[ELEM_NTYPES + ELEM_NMEMB], nk = 0;   /* classes on p's boundary, heaviest first */
    double ck[ELEM_NTYPES + ELEM_NMEMB];
    for (gidx e = 0; e < ne; e++) {
      if (c->part[e] != p) continue;
      int seen = 0;
      for (int i = 0; i < nk; i++) seen |= k[i] == c->cls[e];
      if (seen) continue;
      for (idx_t j = c->xadj[e]; j < c->xadj[e + 1]; j++)
        if (c->part[c->adjncy[j]] != p) {
          int i = nk++;
          for (; i > 0 && ck[i - 1] < c->ce[e]; i--) { k[i] = k[i - 1]; ck[i] = ck[i - 1]; }
          k[i] = c->cls[e]; ck[i] = c->ce[e];
          break;
        }
    }
    int moved = 0;
    for (int i = 0; i < nk && !moved; i++) moved = refine_path_class(c, p, k[i], ck[i]);
    if (!moved) break;
    moves++;
  }
  return moves;
}

/* Greedy: each move takes a boundary element e of an overloaded part p (above the mean by
 * more than REFINE_TOL) to its lightest neighbouring part q when q stays under that bound,
 * or at least ends lighter than p: either way cost[q] + c_e < cost[p], so the sum of
 * squared part costs strictly falls and the passes end. Elements move one at a time in
 * index order: deterministic. A part is never emptied. Returns the number of moves. */
static long refine_greedy(refine_ctx *c, double hi)
{
  long total = 0;
  for (int pass = 0; pass < REFINE_MAX_PASSES; pass++) {
    gidx moved = 0;
    for (gidx e = 0; e < c->m->nelem; e++) {
      int p = c->part[e];
      if (c->cost[p] <= hi || c->count[p] <= 1) continue;
      int q = -1;
      for (idx_t j = c->xadj[e]; j < c->xadj[e + 1]; j++) {
        int r = c->part[c->adjncy[j]];
        if (r != p && (q < 0 || c->cost[r] < c->cost[q] || (c->cost[r] == c->cost[q] && r < q))) q = r;
      }
      if (q < 0) continue;
      /* q may rise to the bound, or beyond it only while staying lighter than p becomes */
      if (!(c->cost[q] + c->ce[e] <= hi || c->cost[q] + c->ce[e] <= c->cost[p] - c->ce[e])) continue;
      refine_move(c, e, q);
      moved++;
    }
    if (!moved) break;
    total += moved;
  }
  return total;
}

void balance_refine(const model *m, const balance_weights *w, const idx_t *xadj,
                    const idx_t *adjncy, int nparts, int *part)
{
  gidx ne = m->nelem;
  size_t np = (size_t)nparts;
  double *cost = ps_calloc(np, sizeof *cost), *ce = ps_malloc((size_t)ne * sizeof *ce);
  gidx *count = ps_calloc(np, sizeof *count);
  int *cls = ps_malloc((size_t)ne * sizeof *cls);
  double total = 0;
  for (gidx e = 0; e < ne; e++) {
    ce[e] = balance_elem_cost(m, w, e);
    cls[e] = balance_elem_costclass(m, e);
    cost[part[e]] += ce[e];
    count[part[e]]++;
    total += ce[e];
  }
  refine_ctx c = {
    .m = m, .xadj = xadj, .adjncy = adjncy, .nparts = nparts, .part = part, .cost = cost,
    .count = count, .ce = ce, .cls = cls, .avg = total / nparts,
    .prev = ps_malloc(np * sizeof(int)), .queue = ps_malloc(np * sizeof(int)),
    .via = ps_malloc(np * sizeof(gidx)), .hptr = ps_malloc((np + 1) * sizeof(gidx)),
    .pptr = ps_malloc((np + 1) * sizeof(gidx)), .pcur = ps_malloc(np * sizeof(gidx)), .plist = ps_malloc((size_t)ne * sizeof(gidx)),
    .undo_e = ps_malloc((size_t)ne * sizeof(gidx)), .undo_from = ps_malloc((size_t)ne * sizeof(int)),
    .hcap = 1024,
  };
  c.hop = ps_malloc(c.hcap * sizeof *c.hop);
  c.hop2 = ps_malloc(c.hcap * sizeof *c.hop2);
  double hi = c.avg * (1 + REFINE_TOL);
  for (int round = 0; round < REFINE_MAX_ROUNDS; round++)
    if (refine_paths(&c, hi) + refine_greedy(&c, hi) == 0) break;
  free(c.prev); free(c.queue); free(c.via); free(c.hptr); free(c.pptr); free(c.pcur); free(c.plist);
  free(c.undo_e); free(c.undo_from); free(c.hop); free(c.hop2);
  free(cost); free(ce); free(count); free(cls);
}

/* distribute.c: pack the global model into one byte buffer, broadcast it, unpack it.
 *
 * Every rank then extracts its own part (decomp.c) and frees the global model, so the
 * peak memory of a rank during set-up is one copy of the model (~100 bytes per element
 * and per node): the scheme handles ~10^7 elements per node of 24 GiB at 8-16 ranks. */
#include "distribute.h"
#include "error.h"

#include <stdlib.h>
#include <string.h>

typedef struct { char *b; size_t n, cap, pos; } packbuf;

static void put(packbuf *p, const void *src, size_t bytes)
{
  if (p->n + bytes > p->cap) {
    p->cap = (p->n + bytes) * 2 + 1024;
    p->b = ps_realloc(p->b, p->cap);
  }
  if (bytes) memcpy(p->b + p->n, src, bytes);
  p->n += bytes;
}

static void get(packbuf *p, void *dst, size_t bytes)
{
  if (bytes) memcpy(dst, p->b + p->pos, bytes);
  p->pos += bytes;
}

/* arrays: the count is packed by the caller; NULL-safe */
static void *get_array(packbuf *p, size_t bytes)
{
  void *a = ps_malloc(bytes);
  get(p, a, bytes);
  return a;
}

#define PUT(p, x) put((p), &(x), sizeof(x))
#define GET(p, x) get((p), &(x), sizeof(x))
#define PUTA(p, a, n) put((p), (a), (size_t)(n) * sizeof *(a))
#define GETA(p, a, n) ((a) = get_array((p), (size_t)(n) * sizeof *(a)))

static void pack_sets(packbuf *p, const set *s, int n)
{
  for (int i = 0; i < n; i++) { PUT(p, s[i]); PUTA(p, s[i].idx, s[i].n); }
}

static set *unpack_sets(packbuf *p, int n)
{
  set *s = ps_calloc((size_t)n, sizeof *s);
  for (int i = 0; i < n; i++) { GET(p, s[i]); GETA(p, s[i].idx, s[i].n); }
  return s;
}

static void pack_model(packbuf *p, const model *m)
{
  PUT(p, *m);
  PUTA(p, m->node_id, m->nnode); PUTA(p, m->X, 3 * m->nnode);
  PUTA(p, m->elem_id, m->nelem); PUTA(p, m->etype, m->nelem); PUTA(p, m->eptr, m->nelem + 1);
  PUTA(p, m->eind, m->eptr[m->nelem]); PUTA(p, m->esec, m->nelem); PUTA(p, m->sigma0, m->nelem);
  PUTA(p, m->mats, m->nmat); PUTA(p, m->secs, m->nsec);
  pack_sets(p, m->nsets, m->nnset); pack_sets(p, m->elsets, m->nelset);
  for (int i = 0; i < m->namp; i++) {
    PUT(p, m->amps[i]); PUTA(p, m->amps[i].t, m->amps[i].n); PUTA(p, m->amps[i].a, m->amps[i].n);
  }
  PUTA(p, m->bcs, m->nbc); PUTA(p, m->init_vel, m->niv); PUTA(p, m->prints, m->nprint);
  for (int s = 0; s < m->nstep; s++) {
    const step *st = &m->steps[s];
    PUT(p, *st);
    PUTA(p, st->bcs, st->nbc); PUTA(p, st->cloads, st->ncload); PUTA(p, st->dloads, st->ndload);
    PUTA(p, st->prints, st->nprint);
  }
}

static void unpack_model(packbuf *p, model *m)
{
  GET(p, *m);
  GETA(p, m->node_id, m->nnode); GETA(p, m->X, 3 * m->nnode);
  GETA(p, m->elem_id, m->nelem); GETA(p, m->etype, m->nelem); GETA(p, m->eptr, m->nelem + 1);
  GETA(p, m->eind, m->eptr[m->nelem]); GETA(p, m->esec, m->nelem); GETA(p, m->sigma0, m->nelem);
  GETA(p, m->mats, m->nmat); GETA(p, m->secs, m->nsec);
  m->nsets = unpack_sets(p, m->nnset); m->elsets = unpack_sets(p, m->nelset);
  m->amps = ps_calloc((size_t)m->namp, sizeof *m->amps);
  for (int i = 0; i < m->namp; i++) {
    GET(p, m->amps[i]); GETA(p, m->amps[i].t, m->amps[i].n); GETA(p, m->amps[i].a, m->amps[i].n);
  }
  GETA(p, m->bcs, m->nbc); GETA(p, m->init_vel, m->niv); GETA(p, m->prints, m->nprint);
  m->steps = ps_calloc((size_t)m->nstep, sizeof *m->steps);
  for (int s = 0; s < m->nstep; s++) {
    step *st = &m->steps[s];
    GET(p, *st);
    GETA(p, st->bcs, st->nbc); GETA(p, st->cloads, st->ncload); GETA(p, st->dloads, st->ndload);
    GETA(p, st->prints, st->nprint);
  }
  m->node_order = m->elem_order = NULL;
  model_build_maps(m);
}

void distribute_model(MPI_Comm comm, model *m)
{
  int rank, nranks;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &nranks);
  if (nranks == 1) return;
  packbuf p = {0};
  if (rank == 0) pack_model(&p, m);
  unsigned long long n = p.n;
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  if (rank != 0) p.b = ps_malloc(n);
  const size_t chunk = (size_t)1 << 30;
  for (size_t off = 0; off < n; off += chunk) {
    size_t c = n - off < chunk ? n - off : chunk;
    MPI_Bcast(p.b + off, (int)c, MPI_BYTE, 0, comm);
  }
  if (rank != 0) { p.n = n; unpack_model(&p, m); }
  free(p.b);
}

/* checkpoint.c: checkpoint files (see checkpoint.h).
 * Layout: header {magic, version, fingerprint, nranks, nnode, meta}, frame times, then
 * per global node 12 doubles (u, v, a, q). */
#include "checkpoint.h"
#include "error.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CKPT_MAGIC 0x4b43504c4f534150ULL /* "PASOLPCK" */
#define CKPT_VERSION 1

typedef struct {
  unsigned long long magic, version, fingerprint;
  long long nranks, nnode;
  ckpt_meta meta;
} ckpt_header;

static unsigned long long fnv(unsigned long long h, const void *p, size_t n)
{
  const unsigned char *b = p;
  for (size_t i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ULL; }
  return h;
}

unsigned long long checkpoint_fingerprint(const model *m)
{
  unsigned long long h = 1469598103934665603ULL;
  h = fnv(h, &m->nnode, sizeof m->nnode);
  h = fnv(h, &m->nelem, sizeof m->nelem);
  h = fnv(h, m->X, (size_t)(3 * m->nnode) * sizeof(real));
  h = fnv(h, m->etype, (size_t)m->nelem * sizeof(int));
  h = fnv(h, m->eind, (size_t)m->eptr[m->nelem] * sizeof(gidx));
  h = fnv(h, &m->nstep, sizeof m->nstep);
  for (int s = 0; s < m->nstep; s++) {
    h = fnv(h, &m->steps[s].dt, sizeof(real));
    h = fnv(h, &m->steps[s].total, sizeof(real));
  }
  return h;
}

/* write all or fail */
static int wr(int fd, const void *p, size_t n)
{
  const char *c = p;
  while (n) {
    ssize_t k = write(fd, c, n);
    if (k < 0) { if (errno == EINTR) continue; return -1; }
    c += k; n -= (size_t)k;
  }
  return 0;
}

int checkpoint_write(MPI_Comm comm, const char *outdir, const model *m, const decomp *d,
                     const ckpt_meta *meta, const real *frame_times, const real *u, const real *v,
                     const real *a, const real *q, char *written, size_t nwritten)
{
  int rank, nranks;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &nranks);
  /* pack owned nodes: gnode + 12 values */
  lidx no = d->nown;
  real *buf = ps_malloc((size_t)(13 * no + 1) * sizeof(real));
  for (lidx l = 0; l < no; l++) {
    real *b = buf + 13 * (size_t)l;
    b[0] = (real)d->gnode[l];
    for (int c = 0; c < 3; c++) {
      b[1 + c] = u[3 * l + c]; b[4 + c] = v[3 * l + c]; b[7 + c] = a[3 * l + c]; b[10 + c] = q[3 * l + c];
    }
  }
  int cnt = 13 * (int)no, *counts = NULL, *displs = NULL;
  real *all = NULL;
  if (rank == 0) {
    counts = ps_malloc((size_t)nranks * sizeof(int));
    displs = ps_malloc((size_t)nranks * sizeof(int));
  }
  MPI_Gather(&cnt, 1, MPI_INT, counts, 1, MPI_INT, 0, comm);
  if (rank == 0) {
    int off = 0;
    for (int r = 0; r < nranks; r++) { displs[r] = off; off += counts[r]; }
    all = ps_malloc((size_t)off * sizeof(real) + 1);
  }
  MPI_Gatherv(buf, cnt, MPI_DOUBLE, all, counts, displs, MPI_DOUBLE, 0, comm);
  free(buf);
  int err = 0;
  char path[1100] = "", tmp[1200], old[1100];
  if (rank == 0) {
    real *vals = ps_calloc((size_t)(12 * m->nnode + 1), sizeof(real));
    for (gidx k = 0; k < m->nnode; k++) {
      const real *b = all + 13 * (size_t)k;
      memcpy(vals + 12 * (size_t)(gidx)b[0], b + 1, 12 * sizeof(real));
    }
    ckpt_header h = {CKPT_MAGIC, CKPT_VERSION, checkpoint_fingerprint(m), nranks, m->nnode, *meta};
    snprintf(path, sizeof path, "%s/checkpoint-%08lld.bin", outdir, meta->total_inc);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || wr(fd, &h, sizeof h) || wr(fd, frame_times, (size_t)meta->nframe * sizeof(real)) ||
        wr(fd, vals, (size_t)(12 * m->nnode) * sizeof(real)) || fsync(fd) != 0) {
      err = ps_error(PS_EINPUT, "cannot write checkpoint %s: %s", tmp, strerror(errno));
      if (fd >= 0) close(fd);
      unlink(tmp);
    } else if (close(fd) != 0 || rename(tmp, path) != 0) {
      err = ps_error(PS_EINPUT, "cannot write checkpoint %s: %s", path, strerror(errno));
      unlink(tmp);
    }
    free(vals);
    /* keep the last two: remove the one before the previous (names carry total_inc) */
    if (!err) {
      static long long prev[2] = {-1, -1};
      if (prev[0] >= 0) {
        snprintf(old, sizeof old, "%s/checkpoint-%08lld.bin", outdir, prev[0]);
        unlink(old);
      }
      prev[0] = prev[1]; prev[1] = meta->total_inc;
    }
  }
  free(all); free(counts); free(displs);
  MPI_Bcast(&err, 1, MPI_INT, 0, comm);
  if (!err && written && nwritten) snprintf(written, nwritten, "%s", path);
  return err;
}

int checkpoint_read(MPI_Comm comm, const char *path, const model *m, const decomp *d,
                    ckpt_meta *meta, real **frame_times, real *u, real *v, real *a, real *q)
{
  int nranks;
  MPI_Comm_size(comm, &nranks);
  FILE *f = fopen(path, "rb");
  CHECK(f, PS_EINPUT, "cannot read checkpoint %s: %s", path, strerror(errno));
  ckpt_header h;
  int st = PS_OK;
  if (fread(&h, sizeof h, 1, f) != 1 || h.magic != CKPT_MAGIC)
    st = ps_error(PS_EINPUT, "%s is not a parasol checkpoint", path);
  else if (h.version != CKPT_VERSION)
    st = ps_error(PS_EINPUT, "%s: checkpoint version %llu, this parasol reads %d", path, h.version, CKPT_VERSION);
  else if (h.fingerprint != checkpoint_fingerprint(m) || h.nnode != m->nnode)
    st = ps_error(PS_EINPUT, "%s was written for a different deck (model fingerprint differs): refusing to restart", path);
  else if (h.nranks != nranks)
    st = ps_error(PS_EINPUT, "%s was written by %lld ranks; restart it with mpirun -np %lld (this run has %d)", path,
                  h.nranks, h.nranks, nranks);
  else if (h.meta.step < 0 || h.meta.step >= m->nstep || h.meta.nframe < 0 || h.meta.nhist < 0 ||
           h.meta.nhist > CKPT_MAX_HIST)
    st = ps_error(PS_EINPUT, "%s: corrupt checkpoint header", path);
  real *vals = NULL;
  if (!st) {
    *meta = h.meta;
    *frame_times = ps_malloc((size_t)(meta->nframe + 1) * sizeof(real));
    vals = ps_malloc((size_t)(12 * m->nnode + 1) * sizeof(real));
    if (fread(*frame_times, sizeof(real), (size_t)meta->nframe, f) != (size_t)meta->nframe ||
        fread(vals, sizeof(real), (size_t)(12 * m->nnode), f) != (size_t)(12 * m->nnode))
      st = ps_error(PS_EINPUT, "%s: truncated checkpoint", path);
  }
  fclose(f);
  if (!st)
    for (lidx l = 0; l < d->nloc; l++) {
      const real *b = vals + 12 * (size_t)d->gnode[l];
      for (int c = 0; c < 3; c++) {
        u[3 * l + c] = b[c]; v[3 * l + c] = b[3 + c]; a[3 * l + c] = b[6 + c];
        if (l < d->nown) q[3 * l + c] = b[9 + c];
      }
    }
  free(vals);
  /* every rank read the same file: agree on the verdict anyway (a rank may lack access) */
  int any = st;
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any && !st) st = ps_error(PS_EINPUT, "cannot read checkpoint %s on every rank", path);
  return st;
}

/* history.c: node-history CSV files (see history.h). */
#include "history.h"
#include "error.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int history_open(MPI_Comm comm, const model *m, const decomp *d, const node_print *prints, int n,
                 const char *outdir, int append, history *h)
{
  int rank, nranks;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &nranks);
  h->n = n;
  h->f = ps_calloc((size_t)n + 1, sizeof *h->f);
  int err = 0;
  for (int k = 0; k < n; k++) {
    history_file *f = &h->f[k];
    const set *s = &m->nsets[prints[k].nset];
    f->nset = prints[k].nset; f->freq = prints[k].freq; f->nnode = s->n;
    snprintf(f->path, sizeof f->path, "%s/history-%s.csv", outdir, s->name);
    f->pos = ps_malloc((size_t)(s->n + 1) * sizeof *f->pos);
    f->lnode = ps_malloc((size_t)(s->n + 1) * sizeof *f->lnode);
    for (gidx i = 0; i < s->n; i++) {
      lidx l = decomp_local(d, s->idx[i]);
      if (l >= 0 && l < d->nown) { f->pos[f->nmine] = (lidx)i; f->lnode[f->nmine++] = l; }
    }
    f->sendbuf = ps_malloc((size_t)(3 * f->nmine + 1) * sizeof(real));
    if (rank == 0) {
      f->counts = ps_malloc((size_t)nranks * sizeof(int));
      f->displs = ps_malloc((size_t)nranks * sizeof(int));
      f->recvbuf = ps_malloc((size_t)(3 * s->n + 1) * sizeof(real));
      f->recvpos = ps_malloc((size_t)(s->n + 1) * sizeof(int));
    }
    int mine = (int)f->nmine;
    MPI_Gather(&mine, 1, MPI_INT, f->counts, 1, MPI_INT, 0, comm);
    int *posi = ps_malloc((size_t)(f->nmine + 1) * sizeof(int));
    for (lidx i = 0; i < f->nmine; i++) posi[i] = (int)f->pos[i];
    if (rank == 0) {
      int off = 0;
      for (int r = 0; r < nranks; r++) { f->displs[r] = off; off += f->counts[r]; }
    }
    MPI_Gatherv(posi, mine, MPI_INT, f->recvpos, f->counts, f->displs, MPI_INT, 0, comm);
    free(posi);
    if (rank == 0) {
      for (int r = 0; r < nranks; r++) { f->counts[r] *= 3; f->displs[r] *= 3; }
      f->fp = fopen(f->path, append ? "a" : "w");
      if (!f->fp) err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
      else if (!append && fprintf(f->fp, "time,node,u1,u2,u3\n") < 0)
        err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
    }
  }
  MPI_Bcast(&err, 1, MPI_INT, 0, comm);
  return err;
}

int history_write(MPI_Comm comm, const model *m, history *h, int inc, real t, const real *u, int force)
{
  int rank;
  MPI_Comm_rank(comm, &rank);
  int err = 0;
  for (int k = 0; k < h->n; k++) {
    history_file *f = &h->f[k];
    if (!force && inc % f->freq != 0) continue;
    for (lidx i = 0; i < f->nmine; i++)
      for (int c = 0; c < 3; c++) f->sendbuf[3 * i + c] = u[3 * f->lnode[i] + c];
    MPI_Gatherv(f->sendbuf, 3 * (int)f->nmine, MPI_DOUBLE, f->recvbuf, f->counts, f->displs,
                MPI_DOUBLE, 0, comm);
    if (rank != 0 || err) continue;
    /* place by set position: rows in set order */
    real *row = ps_malloc((size_t)(3 * f->nnode + 1) * sizeof(real));
    for (gidx i = 0; i < f->nnode; i++)
      memcpy(row + 3 * f->recvpos[i], f->recvbuf + 3 * i, 3 * sizeof(real));
    const set *s = &m->nsets[f->nset];
    for (gidx i = 0; i < f->nnode && !err; i++)
      if (fprintf(f->fp, "%.17g,%lld,%.17g,%.17g,%.17g\n", t, (long long)m->node_id[s->idx[i]],
                  row[3 * i], row[3 * i + 1], row[3 * i + 2]) < 0)
        err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
    if (!err && fflush(f->fp) != 0) err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
    free(row);
  }
  MPI_Bcast(&err, 1, MPI_INT, 0, comm);
  return err;
}

void history_close(history *h)
{
  for (int k = 0; k < h->n; k++) {
    history_file *f = &h->f[k];
    if (f->fp) fclose(f->fp);
    free(f->pos); free(f->lnode); free(f->counts); free(f->displs); free(f->sendbuf);
    free(f->recvbuf); free(f->recvpos);
  }
  free(h->f);
  h->f = NULL; h->n = 0;
}

void history_offsets(const history *h, long long *bytes, int max)
{
  for (int k = 0; k < h->n && k < max; k++) bytes[k] = h->f[k].fp ? (long long)ftell(h->f[k].fp) : 0;
}

int history_truncate(const model *m, const node_print *prints, int n, const char *outdir,
                     const long long *bytes)
{
  for (int k = 0; k < n; k++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/history-%s.csv", outdir, m->nsets[prints[k].nset].name);
    if (truncate(path, (off_t)bytes[k]) != 0)
      return ps_error(PS_EINPUT, "cannot resume %s: %s", path, strerror(errno));
  }
  return PS_OK;
}

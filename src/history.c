/* history.c: node-history CSV files (see history.h). */
#include "history.h"
#include "error.h"

#include <errno.h>
#include <math.h>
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
    f->interval = prints[k].interval; f->next = history_next_time(0.0, f->interval);
    f->u = prints[k].u; f->rf = prints[k].rf; f->nc = 3 * (f->u + f->rf);
    snprintf(f->path, sizeof f->path, "%s/history-%s.csv", outdir, s->name);
    f->pos = ps_malloc((size_t)(s->n + 1) * sizeof *f->pos);
    f->lnode = ps_malloc((size_t)(s->n + 1) * sizeof *f->lnode);
    for (gidx i = 0; i < s->n; i++) {
      lidx l = decomp_local(d, s->idx[i]);
      if (l >= 0 && l < d->nown) { f->pos[f->nmine] = (lidx)i; f->lnode[f->nmine++] = l; }
    }
    f->sendbuf = ps_malloc((size_t)(f->nc * f->nmine + 1) * sizeof(real));
    if (rank == 0) {
      f->counts = ps_malloc((size_t)nranks * sizeof(int));
      f->displs = ps_malloc((size_t)nranks * sizeof(int));
      f->recvbuf = ps_malloc((size_t)(f->nc * s->n + 1) * sizeof(real));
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
      for (int r = 0; r < nranks; r++) { f->counts[r] *= f->nc; f->displs[r] *= f->nc; }
      f->fp = fopen(f->path, append ? "a" : "w");
      if (!f->fp) err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
      else if (!append && fprintf(f->fp, "time,node%s%s\n", f->u ? ",u1,u2,u3" : "", f->rf ? ",rf1,rf2,rf3" : "") < 0)
        err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
    }
  }
  MPI_Bcast(&err, 1, MPI_INT, 0, comm);
  return err;
}

real history_next_time(real t, real interval)
{
  if (!(interval > 0)) return HUGE_VAL;
  return (floor(t / interval + 1e-9) + 1.0) * interval;
}

void history_schedule(history *h, real t)
{
  for (int k = 0; k < h->n; k++) h->f[k].next = history_next_time(t, h->f[k].interval);
}

real history_next(const history *h)
{
  real tn = HUGE_VAL;
  for (int k = 0; k < h->n; k++) if (h->f[k].interval > 0) tn = fmin(tn, h->f[k].next);
  return tn;
}

int history_wants_rf(const history *h)
{
  for (int k = 0; k < h->n; k++) if (h->f[k].rf) return 1;
  return 0;
}

int history_write(MPI_Comm comm, const model *m, history *h, int inc, real ts, real t, const real *u,
                  const real *rf, int force)
{
  int rank;
  MPI_Comm_rank(comm, &rank);
  int err = 0;
  for (int k = 0; k < h->n; k++) {
    history_file *f = &h->f[k];
    const int due = f->interval > 0 ? ts >= f->next - 1e-9 * f->interval : inc % f->freq == 0;
    if (!force && !due) continue;
    if (f->interval > 0) f->next = history_next_time(ts, f->interval);
    const int nc = f->nc;   /* per node: U's 3 values, then RF's */
    for (lidx i = 0; i < f->nmine; i++)
      for (int c = 0; c < 3; c++) {
        if (f->u) f->sendbuf[nc * i + c] = u[3 * f->lnode[i] + c];
        if (f->rf) f->sendbuf[nc * i + nc - 3 + c] = rf[3 * f->lnode[i] + c];
      }
    MPI_Gatherv(f->sendbuf, nc * (int)f->nmine, MPI_DOUBLE, f->recvbuf, f->counts, f->displs,
                MPI_DOUBLE, 0, comm);
    if (rank != 0 || err) continue;
    /* place by set position: rows in set order */
    real *row = ps_malloc((size_t)(nc * f->nnode + 1) * sizeof(real));
    for (gidx i = 0; i < f->nnode; i++)
      memcpy(row + nc * f->recvpos[i], f->recvbuf + nc * i, (size_t)nc * sizeof(real));
    const set *s = &m->nsets[f->nset];
    for (gidx i = 0; i < f->nnode && !err; i++) {
      const real *x = row + nc * i;
      int w = fprintf(f->fp, "%.17g,%lld", t, (long long)m->node_id[s->idx[i]]);
      for (int c = 0; c < nc && w >= 0; c += 3) w = fprintf(f->fp, ",%.17g,%.17g,%.17g", x[c], x[c + 1], x[c + 2]);
      if (w >= 0) w = fputc('\n', f->fp);
      if (w < 0) err = ps_error(PS_EINPUT, "cannot write %s: %s", f->path, strerror(errno));
    }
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

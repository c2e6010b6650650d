/* checkpoint.c: checkpoint files (layout and guarantees in checkpoint.h).
 * A checkpoint is trusted only after its size, magic, version and CRC-32C agree and every
 * header field is in its range: a flipped byte, a cut file or a crafted header is refused
 * with a message, never used to size a buffer, index a node or steer the time loop. */
#include "checkpoint.h"
#include "error.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- CRC-32C: one table of the reflected polynomial, a byte at a time ---- */
static unsigned int crc_table[256];
static int crc_ready;

static void crc_table_build(void)
{
  for (unsigned int i = 0; i < 256; i++) {
    unsigned int c = i;
    for (int k = 0; k < 8; k++) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    crc_table[i] = c;
  }
  crc_ready = 1;
}

unsigned int checkpoint_crc32c(unsigned int crc, const void *p, size_t n)
{
  if (!crc_ready) crc_table_build();
  const unsigned char *b = p;
  crc = ~crc;
  for (size_t i = 0; i < n; i++) crc = crc_table[(crc ^ b[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

void checkpoint_seal(unsigned char *b, size_t n)
{
  ckpt_header h;
  memcpy(&h, b, sizeof h);
  h.crc = 0;
  const unsigned int c = checkpoint_crc32c(0, &h, sizeof h);
  h.crc = checkpoint_crc32c(c, b + sizeof h, n - sizeof h);
  memcpy(b, &h, sizeof h);
}

/* ---- fingerprint: FNV-1a over the values a restart must find unchanged ---- */
static unsigned long long fnv(unsigned long long h, const void *p, size_t n)
{
  const unsigned char *b = p;
  for (size_t i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ULL; }
  return h;
}
#define FNV_VAL(h, x) ((h) = fnv((h), &(x), sizeof(x)))

static unsigned long long fnv_set(unsigned long long h, const set *s)
{
  h = fnv(h, s->name, strnlen(s->name, MODEL_NAME_LEN));
  FNV_VAL(h, s->n);
  if (s->n > 0 && s->idx) h = fnv(h, s->idx, (size_t)s->n * sizeof *s->idx);
  return h;
}

static unsigned long long fnv_bcs(unsigned long long h, gidx n, const bc *b)
{
  FNV_VAL(h, n);
  for (gidx i = 0; i < n; i++) { FNV_VAL(h, b[i].node); FNV_VAL(h, b[i].dof); FNV_VAL(h, b[i].value); }
  return h;
}

static unsigned long long fnv_prints(unsigned long long h, const model *m, int n, const node_print *p)
{
  FNV_VAL(h, n);
  for (int i = 0; i < n; i++) {
    FNV_VAL(h, p[i].freq); FNV_VAL(h, p[i].interval); FNV_VAL(h, p[i].u); FNV_VAL(h, p[i].rf);
    if (p[i].nset >= 0 && p[i].nset < m->nnset) h = fnv_set(h, &m->nsets[p[i].nset]);
  }
  return h;
}

unsigned long long checkpoint_fingerprint(const model *m)
{
  unsigned long long h = 1469598103934665603ULL;
  FNV_VAL(h, m->nnode);
  FNV_VAL(h, m->nelem);
  h = fnv(h, m->X, (size_t)(3 * m->nnode) * sizeof(real));
  /* element types by their file code (kernel_type_code: it does not move when a type is
   * added to the enum), so a checkpoint written before M3D6 and M3D8 existed still restarts */
  for (gidx e = 0; e < m->nelem; e++) {
    const int c = kernel_type_code(m->etype[e]);
    FNV_VAL(h, c);
  }
  h = fnv(h, m->eind, (size_t)m->eptr[m->nelem] * sizeof(gidx));
  /* prestress, by value (a rank may hold NULL for none) */
  for (gidx e = 0; e < m->nelem; e++) { real s0 = m->sigma0 ? m->sigma0[e] : 0.0; FNV_VAL(h, s0); }
  if (m->esec) h = fnv(h, m->esec, (size_t)m->nelem * sizeof(int));
  FNV_VAL(h, m->nmat);
  for (int i = 0; i < m->nmat; i++) {
    const material *t = &m->mats[i];
    FNV_VAL(h, t->E); FNV_VAL(h, t->nu); FNV_VAL(h, t->rho); FNV_VAL(h, t->damping);
    FNV_VAL(h, t->damping_beta); FNV_VAL(h, t->damping_hourglass);
    FNV_VAL(h, t->has_elastic); FNV_VAL(h, t->no_compression);
  }
  FNV_VAL(h, m->nsec);
  for (int i = 0; i < m->nsec; i++) {
    const section *t = &m->secs[i];
    FNV_VAL(h, t->kind); FNV_VAL(h, t->material); FNV_VAL(h, t->value);
    if (t->elset >= 0 && t->elset < m->nelset) h = fnv_set(h, &m->elsets[t->elset]);
  }
  FNV_VAL(h, m->namp);
  for (int i = 0; i < m->namp; i++) {
    FNV_VAL(h, m->amps[i].n);
    h = fnv(h, m->amps[i].t, (size_t)m->amps[i].n * sizeof(real));
    h = fnv(h, m->amps[i].a, (size_t)m->amps[i].n * sizeof(real));
  }
  h = fnv_bcs(h, m->nbc, m->bcs);
  h = fnv_bcs(h, m->niv, m->init_vel);
  FNV_VAL(h, m->output_freq); FNV_VAL(h, m->output_interval);
  h = fnv_prints(h, m, m->nprint, m->prints);
  FNV_VAL(h, m->nstep);
  for (int s = 0; s < m->nstep; s++) {
    const step *st = &m->steps[s];
    FNV_VAL(h, st->kind); FNV_VAL(h, st->alpha); FNV_VAL(h, st->dt); FNV_VAL(h, st->total);
    FNV_VAL(h, st->direct); FNV_VAL(h, st->dt_min); FNV_VAL(h, st->dt_max); FNV_VAL(h, st->err_tol); FNV_VAL(h, st->newton_target);
    h = fnv_bcs(h, st->nbc, st->bcs);
    FNV_VAL(h, st->ncload);
    for (gidx i = 0; i < st->ncload; i++) {
      FNV_VAL(h, st->cloads[i].node); FNV_VAL(h, st->cloads[i].dof);
      FNV_VAL(h, st->cloads[i].value); FNV_VAL(h, st->cloads[i].amp);
    }
    FNV_VAL(h, st->ndload);
    for (int i = 0; i < st->ndload; i++) {
      const dload *l = &st->dloads[i];
      FNV_VAL(h, l->kind); FNV_VAL(h, l->value); FNV_VAL(h, l->amp);
      h = fnv(h, l->dir, sizeof l->dir);
      if (l->elset >= 0 && l->elset < m->nelset) h = fnv_set(h, &m->elsets[l->elset]);
    }
    FNV_VAL(h, st->output_freq); FNV_VAL(h, st->output_interval);
    h = fnv_prints(h, m, st->nprint, st->prints);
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

/* "%s/checkpoint-%08lld.bin" (+ suffix), allocated: no fixed buffer to cut a long --out */
static char *ckpt_path(const char *outdir, long long total_inc, const char *suffix)
{
  int n = snprintf(NULL, 0, "%s/checkpoint-%08lld.bin%s", outdir, total_inc, suffix);
  char *s = ps_malloc((size_t)n + 1);
  snprintf(s, (size_t)n + 1, "%s/checkpoint-%08lld.bin%s", outdir, total_inc, suffix);
  return s;
}

/* "checkpoint-NNNNNNNN.bin" or its ".tmp": 1 and *n, else 0 */
static int ckpt_name_inc(const char *name, long long *n)
{
  static const char pre[] = "checkpoint-";
  if (strncmp(name, pre, sizeof pre - 1) != 0) return 0;
  const char *d = name + sizeof pre - 1, *e = d;
  while (*e >= '0' && *e <= '9') e++;
  if (e - d < 8 || e - d > 18 || (strcmp(e, ".bin") != 0 && strcmp(e, ".bin.tmp") != 0)) return 0;
  *n = strtoll(d, NULL, 10);
  return 1;
}

/* Rank 0: remove the checkpoints in outdir (and their .tmp) of run increments after inc:
 * another run's, which must never pass for this run's newest. */
static int ckpt_prune(const char *outdir, long long inc)
{
  DIR *dir = opendir(outdir);
  if (!dir) return ps_error(PS_EINPUT, "cannot read %s: %s", outdir, strerror(errno));
  struct dirent *de;
  int err = 0;
  while (!err && (de = readdir(dir))) {
    long long n;
    if (!ckpt_name_inc(de->d_name, &n) || n <= inc) continue;
    const size_t np = strlen(outdir) + strlen(de->d_name) + 2;
    char *path = ps_malloc(np);
    snprintf(path, np, "%s/%s", outdir, de->d_name);
    if (unlink(path) != 0 && errno != ENOENT)
      err = ps_error(PS_EINPUT, "cannot remove %s, a checkpoint of a later increment than this run's: %s", path,
                     strerror(errno));
    free(path);
  }
  closedir(dir);
  return err;
}


/* rank 0: the run increments of the last two checkpoints written (-1: none), the older one
 * removed when the next is written */
static long long ckpt_prev[2] = {-1, -1};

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
  char *path = NULL;
  if (rank == 0) {
    real *vals = ps_calloc((size_t)(12 * m->nnode + 1), sizeof(real));
    for (gidx k = 0; k < m->nnode; k++) {
      const real *b = all + 13 * (size_t)k;
      memcpy(vals + 12 * (size_t)(gidx)b[0], b + 1, 12 * sizeof(real));
    }
    const size_t nft = (size_t)(meta->nframe > 0 ? meta->nframe : 0), nval = (size_t)(12 * m->nnode);
    ckpt_header h;
    memset(&h, 0, sizeof h);   /* padding bytes too: the file is the same for the same state */
    h.magic = CKPT_MAGIC; h.version = CKPT_VERSION; h.fingerprint = checkpoint_fingerprint(m);
    h.nranks = nranks; h.nnode = m->nnode;
    memcpy(&h.meta, meta, sizeof h.meta);
    /* sizes of the first CKPT_MAX_HIST histories; a restart reads every one from its rows */
    if (h.meta.nhist > CKPT_MAX_HIST) h.meta.nhist = CKPT_MAX_HIST;
    h.payload_bytes = (unsigned long long)((nft + nval) * sizeof(real));
    h.header_bytes = (unsigned int)sizeof h;
    h.crc = 0;
    unsigned int crc = checkpoint_crc32c(0, &h, sizeof h);
    crc = checkpoint_crc32c(crc, frame_times, nft * sizeof(real));
    h.crc = checkpoint_crc32c(crc, vals, nval * sizeof(real));
    path = ckpt_path(outdir, meta->total_inc, "");
    char *tmp = ckpt_path(outdir, meta->total_inc, ".tmp");
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || wr(fd, &h, sizeof h) || wr(fd, frame_times, nft * sizeof(real)) ||
        wr(fd, vals, nval * sizeof(real)) || fsync(fd) != 0) {
      err = ps_error(PS_EINPUT, "cannot write checkpoint %s: %s", tmp, strerror(errno));
      if (fd >= 0) close(fd);
      unlink(tmp);
    } else if (close(fd) != 0 || rename(tmp, path) != 0) {
      err = ps_error(PS_EINPUT, "cannot write checkpoint %s: %s", path, strerror(errno));
      unlink(tmp);
    }
    free(tmp);
    free(vals);
    /* the first checkpoint of a fresh run: a previous run's of later increments go (a
     * restart has done so in checkpoint_prune) */
    if (!err && ckpt_prev[1] < 0) err = ckpt_prune(outdir, meta->total_inc);
    /* keep the last two: remove the one before the previous (names carry total_inc) */
    if (!err) {
      if (ckpt_prev[0] >= 0 && ckpt_prev[0] != meta->total_inc) {
        char *old = ckpt_path(outdir, ckpt_prev[0], "");
        unlink(old);
        free(old);
      }
      ckpt_prev[0] = ckpt_prev[1]; ckpt_prev[1] = meta->total_inc;
    }
  }
  free(all); free(counts); free(displs);
  MPI_Bcast(&err, 1, MPI_INT, 0, comm);
  if (!err && written && nwritten) snprintf(written, nwritten, "%s", path ? path : "");
  free(path);
  return err;
}

/* The largest set a *NODE PRINT of the model writes: bounds a history file's size. */
static gidx ckpt_max_print_nodes(const model *m)
{
  gidx mx = 0;
  for (int s = -1; s < m->nstep; s++) {
    int n = s < 0 ? m->nprint : m->steps[s].nprint;
    const node_print *p = s < 0 ? m->prints : m->steps[s].prints;
    for (int i = 0; i < n; i++)
      if (p[i].nset >= 0 && p[i].nset < m->nnset && m->nsets[p[i].nset].n > mx) mx = m->nsets[p[i].nset].n;
  }
  return mx;
}

/* Every field of a checksummed header against the deck: 0, or the message. */
static int ckpt_check_meta(const char *path, const model *m, const ckpt_meta *c, const real *ft)
{
#define BAD(...) do { char why_[512]; snprintf(why_, sizeof why_, __VA_ARGS__); \
    return ps_error(PS_EINPUT, "%s: corrupt checkpoint header: %s", path, why_); } while (0)
  if (c->step < 0 || c->step >= m->nstep) BAD("step %d, the deck has steps 1..%d", c->step + 1, m->nstep);
  const step *st = &m->steps[c->step];
  /* the increment's bound: the step time, or automatic increments' dt_max if larger */
  real dt_lo, dt_hi;
  step_dt_bounds(st, &dt_lo, &dt_hi);
  const real T = st->total, dt_bound = fmax(T, dt_hi);
  if (!(c->dt > 0) || !isfinite(c->dt) || c->dt > dt_bound * (1 + 1e-9))
    BAD("dt = %.17g is not in (0, %.17g] (step %d's largest increment)", c->dt, dt_bound, c->step + 1);
  if (!isfinite(c->t) || c->t < 0 || c->t > T * (1 + 1e-9))
    BAD("t = %.17g is not in [0, %.17g] (step %d's time)", c->t, T, c->step + 1);
  if (c->total_inc < 0 || c->total_inc > (1LL << 50)) BAD("total_inc = %lld is not a count of increments", c->total_inc);
  if (c->inc < 0 || c->inc > c->total_inc) BAD("inc = %lld is not in [0, total_inc = %lld]", c->inc, c->total_inc);
  if (c->inc == 0 && c->t > 0) BAD("t = %.17g after 0 increments of the step", c->t);
  if (c->easy < 0) BAD("easy = %d is negative", c->easy);
  if (c->newton < 0 || c->gmres < 0 || c->cutbacks < 0)
    BAD("negative iteration counts (newton %lld, gmres %lld, cut-backs %lld)", c->newton, c->gmres, c->cutbacks);
  /* a frame at each step's start, one per increment at most, one after a failure */
  if (c->nframe < 0 || c->nframe > c->total_inc + m->nstep + 1)
    BAD("nframe = %d is not in [0, %lld]", c->nframe, c->total_inc + m->nstep + 1);
  for (int k = 0; k < c->nframe; k++)
    if (!isfinite(ft[k]) || ft[k] < 0 || (k && ft[k] < ft[k - 1])) BAD("frame time %d = %.17g", k + 1, ft[k]);
  const int np = m->nprint + st->nprint;
  if (c->nhist < 0 || c->nhist > CKPT_MAX_HIST || c->nhist > np)
    BAD("nhist = %d, step %d has %d *NODE PRINT request%s", c->nhist, c->step + 1, np, np == 1 ? "" : "s");
  /* a row is at most ~200 characters (time, node id, u and rf: six %.17g values): 320 per
   * row, per node of the largest printed set, per increment, and a header line per step */
  const double hmax = 256.0 + 128.0 * m->nstep + 320.0 * (double)(c->total_inc + 1) * (double)ckpt_max_print_nodes(m);
  for (int k = 0; k < c->nhist; k++)
    if (c->hist_bytes[k] < 0 || (double)c->hist_bytes[k] > hmax)
      BAD("history %d size %lld is not in [0, %.0f]", k + 1, c->hist_bytes[k], hmax);
  return 0;
#undef BAD
}

/* Rank-local: read and verify the whole file; *vals, *ft allocated on success. */
static int ckpt_load(const char *path, const model *m, ckpt_header *h, real **ft, real **vals)
{
  *ft = NULL; *vals = NULL;
  int fd = open(path, O_RDONLY);
  CHECK(fd >= 0, PS_EINPUT, "cannot read checkpoint %s: %s", path, strerror(errno));
  struct stat sb;
  if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
    close(fd);
    return ps_error(PS_EINPUT, "%s is not a parasol checkpoint (not a regular file)", path);
  }
  const unsigned long long size = (unsigned long long)sb.st_size;
  FILE *f = fdopen(fd, "rb");
  if (!f) { close(fd); return ps_error(PS_EINPUT, "cannot read checkpoint %s: %s", path, strerror(errno)); }
  int st = PS_OK;
  memset(h, 0, sizeof *h);
  const unsigned long long nval = 12ULL * (unsigned long long)m->nnode;
  if (size < sizeof *h || fread(h, sizeof *h, 1, f) != 1 || h->magic != CKPT_MAGIC)
    st = ps_error(PS_EINPUT, "%s is not a parasol checkpoint", path);
  else if (h->version != CKPT_VERSION)
    st = ps_error(PS_EINPUT, "%s: checkpoint version %llu, this parasol reads %d (rerun the run that wrote it with this build)",
                  path, h->version, CKPT_VERSION);
  else if (h->header_bytes != sizeof *h)
    st = ps_error(PS_EINPUT, "%s: corrupt checkpoint header: header of %u bytes, expected %zu", path, h->header_bytes, sizeof *h);
  else if (h->nnode != m->nnode)
    st = ps_error(PS_EINPUT, "%s was written for a different deck (%lld nodes, this deck has %lld): refusing to restart",
                  path, h->nnode, (long long)m->nnode);
  /* the sizes before anything is allocated: nframe only as large as the file allows */
  else if (h->meta.nframe < 0 || (unsigned long long)h->meta.nframe > (size - sizeof *h) / sizeof(real) ||
           h->payload_bytes != ((unsigned long long)h->meta.nframe + nval) * sizeof(real) ||
           size != sizeof *h + h->payload_bytes)
    st = ps_error(PS_EINPUT, "%s: checkpoint of %llu bytes, its header describes %llu (truncated or damaged)", path, size,
                  (unsigned long long)sizeof *h + ((unsigned long long)(h->meta.nframe > 0 ? h->meta.nframe : 0) + nval) * sizeof(real));
  if (!st) {
    *ft = ps_malloc((size_t)(h->meta.nframe + 1) * sizeof(real));
    *vals = ps_malloc((size_t)(nval + 1) * sizeof(real));
    if (fread(*ft, sizeof(real), (size_t)h->meta.nframe, f) != (size_t)h->meta.nframe ||
        fread(*vals, sizeof(real), (size_t)nval, f) != (size_t)nval)
      st = ps_error(PS_EINPUT, "%s: truncated checkpoint", path);
  }
  fclose(f);
  if (!st) {
    ckpt_header z = *h;
    z.crc = 0;
    unsigned int crc = checkpoint_crc32c(0, &z, sizeof z);
    crc = checkpoint_crc32c(crc, *ft, (size_t)h->meta.nframe * sizeof(real));
    crc = checkpoint_crc32c(crc, *vals, (size_t)nval * sizeof(real));
    if (crc != h->crc)
      st = ps_error(PS_EINPUT, "%s: checksum mismatch (CRC-32C %08x, the header says %08x): the file is damaged",
                    path, crc, h->crc);
  }
  if (!st && h->fingerprint != checkpoint_fingerprint(m))
    st = ps_error(PS_EINPUT, "%s was written for a different deck (model fingerprint differs: geometry, materials, "
                  "sections, loads, steps or output requests): refusing to restart", path);
  /* the writer's rank count is information only: the payload is in global node order */
  if (!st && (h->nranks < 1 || h->nranks > CKPT_MAX_RANKS))
    st = ps_error(PS_EINPUT, "%s: corrupt checkpoint header: %lld ranks", path, h->nranks);
  if (!st) st = ckpt_check_meta(path, m, &h->meta, *ft);
  for (unsigned long long i = 0; !st && i < nval; i++)
    if (!isfinite((*vals)[i]))
      st = ps_error(PS_EINPUT, "%s: node %lld has a non-finite %s in the checkpoint", path,
                    (long long)m->node_id[i / 12], (const char *[]){"displacement", "velocity", "acceleration", "force"}[(i % 12) / 3]);
  if (st) { free(*ft); free(*vals); *ft = *vals = NULL; }
  return st;
}

int checkpoint_load(const char *path, const model *m, ckpt_meta *meta, real **frame_times, real **vals,
                    int *nranks_written)
{
  ckpt_header h;
  CALL(ckpt_load(path, m, &h, frame_times, vals));
  *meta = h.meta;
  if (nranks_written) *nranks_written = (int)h.nranks;
  return PS_OK;
}

int checkpoint_read(MPI_Comm comm, const char *path, const model *m, const decomp *d,
                    ckpt_meta *meta, real **frame_times, real *u, real *v, real *a, real *q,
                    int *nranks_written)
{
  ckpt_header h;
  real *ft = NULL, *vals = NULL;
  int st = ckpt_load(path, m, &h, &ft, &vals);
  if (!st) {
    *meta = h.meta;
    if (nranks_written) *nranks_written = (int)h.nranks;
    *frame_times = ft;
    for (lidx l = 0; l < d->nloc; l++) {
      const real *b = vals + 12 * (size_t)d->gnode[l];
      for (int c = 0; c < 3; c++) {
        u[3 * l + c] = b[c]; v[3 * l + c] = b[3 + c]; a[3 * l + c] = b[6 + c];
        if (l < d->nown) q[3 * l + c] = b[9 + c];
      }
    }
  }
  free(vals);
  /* every rank read the same file: agree on the verdict anyway (a rank may lack access) */
  int any = st;
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any && !st) {
    st = ps_error(PS_EINPUT, "cannot read checkpoint %s on every rank", path);
    free(ft);
    *frame_times = NULL;
  }
  return st;
}

int checkpoint_prune(const char *outdir, long long inc)
{
  CALL(ckpt_prune(outdir, inc));
  ckpt_prev[0] = -1; ckpt_prev[1] = inc;
  return PS_OK;
}

/* vtk.c: VTK XML output — .vtu pieces (inline base64 binary), .pvtu per frame, run.pvd.
 *
 * Format (VTK XML file-format spec, UnstructuredGrid version 1.0):
 *   - format="binary" arrays are base64 of [UInt64 byte count][raw bytes], the count and the
 *     data encoded as two separate base64 runs, exactly as vtkXMLWriter writes them.
 *   - compressed (compressor="vtkZLibDataCompressor", the default; PARASOL_VTK_ZLIB=0 turns it
 *     off): each array's bytes cut into blocks of VTK_ZBLOCK bytes, each block deflated on its
 *     own (zlib compress2); the header [number of blocks][block size][size of the last block,
 *     0 when it is full][compressed size of each block], UInt64 each, is one base64 run and
 *     the compressed blocks back to back another, as vtkXMLWriter writes them.
 *   - byte_order is the host's, detected at run time (no byte swapping needed).
 *   - PARASOL_VTK_ASCII=1 in the environment switches the .vtu arrays to format="ascii"
 *     (readable by eye; floats as %.17g so ASCII and binary hold the same values).
 * Every file is written to PATH.tmp, flushed and closed with every return value checked, then
 * renamed over PATH: a full disk or a killed run never leaves a truncated file under the final
 * name (readers such as ParaView see the previous complete run.pvd, or none). */
#include "vtk.h"
#include "env.h"
#include "fsutil.h"

#include "error.h"
#include "kernel.h"

#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

/* VTK cell type per ELEM_* code and the node count it needs. Abaqus M3D9 numbers corners,
 * then mid-edges (1-2, 2-3, 3-4, 4-1), then the centre: the VTK_BIQUADRATIC_QUAD order; M3D6
 * (corners, mid-edges 1-2, 2-3, 3-1) and M3D8 (corners, mid-edges as M3D9) are in
 * VTK_QUADRATIC_TRIANGLE's and VTK_QUADRATIC_QUAD's order. So connectivity is copied in deck
 * order for every type. */
static const unsigned char vtk_cell_type[ELEM_NTYPES] = {
  [ELEM_M3D3] = 5, [ELEM_M3D4] = 9, [ELEM_M3D9] = 28, [ELEM_M3D6] = 22, [ELEM_M3D8] = 23,
  [ELEM_T3D2] = 3, [ELEM_MASS] = 1};
static const int vtk_cell_nnode[ELEM_NTYPES] = {
  [ELEM_M3D3] = 3, [ELEM_M3D4] = 4, [ELEM_M3D9] = 9, [ELEM_M3D6] = 6, [ELEM_M3D8] = 8,
  [ELEM_T3D2] = 2, [ELEM_MASS] = 1};

/* ---- a checked output stream with a base64 encoder ---- */

typedef struct {
  FILE *f;
  int err;           /* first errno met (0: none) */
  unsigned char in[3];
  int nin;           /* bytes pending in in[] */
  char buf[4096];    /* encoded characters not yet handed to stdio */
  size_t nbuf;
  /* zlib (one array at a time): the block being filled, the compressed blocks so far */
  int zlib;
  unsigned char *blk, *z;
  size_t nblk, nz, capz;
  uint64_t *hdr;     /* 3 + blocks: the compression header */
  size_t nhdr, caphdr;
} vtk_out;

/* vtkXMLWriter's default block size (32 KiB) and zlib's fastest level: level 6 (zlib's
 * default) took 1.7-1.8x its CPU time per frame for frames only 1-1.5 % smaller (the airbag
 * and G12 frames of docs/OUTPUT.md) */
#define VTK_ZBLOCK 32768
#define VTK_ZLEVEL 1

static const char vtk_b64[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static void vtk_out_raw(vtk_out *o, const char *s, size_t n)
{
  if (o->err || n == 0) return;
  errno = 0;
  if (fwrite(s, 1, n, o->f) != n) o->err = errno ? errno : EIO;
}

static void vtk_out_printf(vtk_out *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void vtk_out_printf(vtk_out *o, const char *fmt, ...)
{
  va_list ap;
  if (o->err) return;
  errno = 0;
  va_start(ap, fmt);
  int n = vfprintf(o->f, fmt, ap);
  va_end(ap);
  if (n < 0) o->err = errno ? errno : EIO;
}

static void vtk_b64_flushbuf(vtk_out *o)
{
  vtk_out_raw(o, o->buf, o->nbuf);
  o->nbuf = 0;
}

static void vtk_b64_group(vtk_out *o, const unsigned char *b, int n)
{
  unsigned v = (unsigned)b[0] << 16 | (unsigned)(n > 1 ? b[1] : 0) << 8 | (n > 2 ? b[2] : 0);
  if (o->nbuf + 4 > sizeof o->buf) vtk_b64_flushbuf(o);
  o->buf[o->nbuf++] = vtk_b64[v >> 18 & 63];
  o->buf[o->nbuf++] = vtk_b64[v >> 12 & 63];
  o->buf[o->nbuf++] = n > 1 ? vtk_b64[v >> 6 & 63] : '=';
  o->buf[o->nbuf++] = n > 2 ? vtk_b64[v & 63] : '=';
}

static void vtk_b64_put(vtk_out *o, const void *data, size_t n)
{
  const unsigned char *p = data;
  while (n > 0 && o->nin > 0 && o->nin < 3) { o->in[o->nin++] = *p++; n--; }
  if (o->nin == 3) { vtk_b64_group(o, o->in, 3); o->nin = 0; }
  for (; n >= 3; p += 3, n -= 3) vtk_b64_group(o, p, 3);
  while (n > 0) { o->in[o->nin++] = *p++; n--; }
}

/* End one base64 run (pads the last group) and hand everything to stdio. */
static void vtk_b64_end(vtk_out *o)
{
  if (o->nin) vtk_b64_group(o, o->in, o->nin);
  o->nin = 0;
  vtk_b64_flushbuf(o);
}

/* ---- one binary array: header + data, plain or zlib-compressed ---- */

static void vtk_bin_begin(vtk_out *o, uint64_t nbytes)
{
  if (!o->zlib) {
    vtk_b64_put(o, &nbytes, sizeof nbytes);
    vtk_b64_end(o);
    return;
  }
  if (!o->blk) o->blk = ps_malloc(VTK_ZBLOCK);
  o->nblk = o->nz = 0;
  o->nhdr = 3;
  if (o->caphdr < 3) { o->caphdr = 64; o->hdr = ps_realloc(o->hdr, o->caphdr * sizeof *o->hdr); }
  o->hdr[0] = 0; o->hdr[1] = VTK_ZBLOCK; o->hdr[2] = 0;
}

/* Deflate the block in o->blk (o->nblk bytes) onto o->z, its size into the header. */
static void vtk_zblock(vtk_out *o)
{
  uLong bound = compressBound((uLong)o->nblk);
  if (o->nz + bound > o->capz) {
    o->capz = 2 * o->capz + bound;
    o->z = ps_realloc(o->z, o->capz);
  }
  uLongf n = bound;
  if (compress2(o->z + o->nz, &n, o->blk, (uLong)o->nblk, VTK_ZLEVEL) != Z_OK) {
    if (!o->err) o->err = ENOMEM;
    n = 0;
  }
  if (o->nhdr == o->caphdr) { o->caphdr *= 2; o->hdr = ps_realloc(o->hdr, o->caphdr * sizeof *o->hdr); }
  o->hdr[o->nhdr++] = n;
  o->hdr[0]++;
  o->hdr[2] = o->nblk == VTK_ZBLOCK ? 0 : o->nblk;
  o->nz += n;
  o->nblk = 0;
}

static void vtk_bin_put(vtk_out *o, const void *data, size_t n)
{
  if (!o->zlib) { vtk_b64_put(o, data, n); return; }
  const unsigned char *p = data;
  while (n > 0) {
    size_t k = VTK_ZBLOCK - o->nblk < n ? VTK_ZBLOCK - o->nblk : n;
    memcpy(o->blk + o->nblk, p, k);
    o->nblk += k; p += k; n -= k;
    if (o->nblk == VTK_ZBLOCK) vtk_zblock(o);
  }
}

static void vtk_bin_end(vtk_out *o)
{
  if (o->zlib) {
    if (o->nblk) vtk_zblock(o);
    vtk_b64_put(o, o->hdr, o->nhdr * sizeof *o->hdr);
    vtk_b64_end(o);
    vtk_b64_put(o, o->z, o->nz);
  }
  vtk_b64_end(o);
}

static int vtk_host_little(void)
{
  const uint16_t one = 1;
  return *(const unsigned char *)&one == 1;
}

/* ---- files ---- */

static int vtk_open(vtk_out *o, const char *tmp, const char *path)
{
  memset(o, 0, sizeof *o);
  errno = 0;
  o->f = fopen(tmp, "wb");
  if (!o->f) return ps_error(PS_EINPUT, "cannot write %s: %s", path, strerror(errno));
  return 0;
}

/* Flush, close and rename tmp over path; on any failure remove tmp and raise. */
static int vtk_close(vtk_out *o, const char *tmp, const char *path)
{
  errno = 0;
  if (!o->err && fflush(o->f) != 0) o->err = errno ? errno : EIO;
  if (!o->err && ferror(o->f)) o->err = errno ? errno : EIO;
  errno = 0;
  if (fclose(o->f) != 0 && !o->err) o->err = errno ? errno : EIO;
  o->f = NULL;
  PS_FREE(o->blk); PS_FREE(o->z); PS_FREE(o->hdr);
  if (o->err) {
    unlink(tmp);
    return ps_error(PS_EINPUT, "cannot write %s: %s", path, strerror(o->err));
  }
  if (rename(tmp, path) != 0) {
    int e = errno;
    unlink(tmp);
    return ps_error(PS_EINPUT, "cannot write %s: %s", path, strerror(e));
  }
  return 0;
}

static char *vtk_path(const char *fmt, const char *outdir, int frame, int rank)
{
  int n = snprintf(NULL, 0, fmt, outdir, frame, rank);
  char *s = ps_malloc((size_t)n + 1);
  snprintf(s, (size_t)n + 1, fmt, outdir, frame, rank);
  return s;
}

real vtk_frame_time(real t)
{
  if (!isfinite(t) || t == 0) return t;
  char buf[32];
  snprintf(buf, sizeof buf, "%.12g", t);
  return strtod(buf, NULL);
}

/* zlib compression unless PARASOL_VTK_ZLIB is set to 0 */
static int vtk_zlib_on(void)
{
  const char *z = env()->vtk_zlib;
  return !(z && strcmp(z, "0") == 0);
}

/* ---- .vtu arrays ---- */

/* The scalar kinds the piece writes. */
enum { VTK_F64, VTK_I64, VTK_I32, VTK_U8 };
static const char *const vtk_type_name[] = {"Float64", "Int64", "Int32", "UInt8"};
static const size_t vtk_type_size[] = {8, 8, 4, 1};

/* Which array, with its source: one generator fills value k (0 <= k < count) of the array. */
typedef enum {
  A_POINTS, A_X, A_U, A_V, A_NODE_ID,
  A_CONN, A_OFFSETS, A_TYPES,
  A_ETYPE, A_EID, A_RANK, A_WFRAC, A_PSTRESS, A_STRESS, A_STRAIN, A_TIME
} vtk_array_id;

typedef union { double f; int64_t i64; int32_t i32; uint8_t u8; } vtk_value;

static vtk_value vtk_array_value(vtk_array_id a, const vtk_piece *p, size_t k)
{
  vtk_value v;
  memset(&v, 0, sizeof v);
  switch (a) {
  case A_POINTS: v.f = p->X[k]; break;
  case A_X: v.f = p->X[k] + p->u[k]; break;
  case A_U: v.f = p->u[k]; break;
  case A_V: v.f = p->v[k]; break;
  case A_NODE_ID: v.i64 = p->node_id[k]; break;
  case A_CONN: v.i64 = p->cell_conn[k]; break;
  case A_OFFSETS: v.i64 = (int64_t)p->cell_ptr[k + 1] - p->cell_ptr[0]; break;
  case A_TYPES: v.u8 = vtk_cell_type[p->cell_type[k]]; break;
  case A_ETYPE: v.i32 = (int32_t)kernel_type_code(p->cell_type[k]); break;
  case A_EID: v.i64 = p->cell_id[k]; break;
  case A_RANK: v.i32 = (int32_t)p->rank; break;
  case A_WFRAC: v.f = p->wrinkle_frac ? p->wrinkle_frac[k] : 0.0; break;
  case A_PSTRESS: v.f = p->pstress ? p->pstress[k] : 0.0; break;
  case A_STRESS: v.f = p->stress ? p->stress[k] : 0.0; break;
  case A_STRAIN: v.f = p->strain ? p->strain[k] : 0.0; break;
  case A_TIME: v.f = vtk_frame_time(p->time); break;
  }
  return v;
}

/* Component names ParaView shows (NULL: its defaults X, Y, Z or 0, 1, ...). */
static const char *const vtk_sym_names[] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};
#define VTK_SYM_COMPONENTS \
  " ComponentName0=\"XX\" ComponentName1=\"YY\" ComponentName2=\"ZZ\" ComponentName3=\"XY\"" \
  " ComponentName4=\"YZ\" ComponentName5=\"XZ\""
static const char *const vtk_wfrac_names[] = {"taut", "wrinkled", "slack"};
static const char *const vtk_pstress_names[] = {"major", "minor"};

/* One <DataArray>: count values of kind type in ncomp components (cnames: their names or
 * NULL); tuples > 0 writes NumberOfTuples (field data). */
static void vtk_write_array(vtk_out *o, int ascii, const char *name, int type, int ncomp,
                            const char *const *cnames, vtk_array_id a, const vtk_piece *p,
                            size_t count, int tuples)
{
  vtk_out_printf(o, "        <DataArray type=\"%s\" Name=\"%s\"", vtk_type_name[type], name);
  if (ncomp > 1) vtk_out_printf(o, " NumberOfComponents=\"%d\"", ncomp);
  for (int c = 0; cnames && c < ncomp; c++) vtk_out_printf(o, " ComponentName%d=\"%s\"", c, cnames[c]);
  if (tuples > 0) vtk_out_printf(o, " NumberOfTuples=\"%d\"", tuples);
  vtk_out_printf(o, " format=\"%s\">\n          ", ascii ? "ascii" : "binary");
  if (ascii) {
    for (size_t k = 0; k < count && !o->err; k++) {
      vtk_value v = vtk_array_value(a, p, k);
      const char *sep = (k + 1) % 6 == 0 ? "\n          " : " ";
      switch (type) {
      case VTK_F64: vtk_out_printf(o, "%.17g%s", v.f, sep); break;
      case VTK_I64: vtk_out_printf(o, "%" PRId64 "%s", v.i64, sep); break;
      case VTK_I32: vtk_out_printf(o, "%" PRId32 "%s", v.i32, sep); break;
      default: vtk_out_printf(o, "%u%s", (unsigned)v.u8, sep); break;
      }
    }
  } else {
    vtk_bin_begin(o, (uint64_t)count * vtk_type_size[type]);
    for (size_t k = 0; k < count && !o->err; k++) {
      vtk_value v = vtk_array_value(a, p, k);
      vtk_bin_put(o, &v, vtk_type_size[type]); /* union members all start at byte 0 */
    }
    vtk_bin_end(o);
  }
  vtk_out_printf(o, "\n        </DataArray>\n");
}

/* Inputs a piece must satisfy; a violation is a bug in the caller. */
static int vtk_check_piece(const vtk_piece *p)
{
  CHECK(p->nnode >= 0 && p->ncell >= 0, PS_EINTERNAL, "vtk: negative node or cell count");
  CHECK(p->nnode == 0 || (p->node_id && p->X && p->u && p->v), PS_EINTERNAL,
        "vtk: missing node arrays");
  CHECK(p->ncell == 0 || (p->cell_type && p->cell_ptr && p->cell_conn && p->cell_id),
        PS_EINTERNAL, "vtk: missing cell arrays");
  for (lidx e = 0; e < p->ncell; e++) {
    int t = p->cell_type[e];
    CHECK(t >= 0 && t < ELEM_NTYPES, PS_EINTERNAL, "vtk: cell %d has unknown type %d", (int)e, t);
    CHECK(p->cell_ptr[e + 1] - p->cell_ptr[e] == vtk_cell_nnode[t], PS_EINTERNAL,
          "vtk: cell %d (type %d) has %d nodes, expected %d", (int)e, t,
          (int)(p->cell_ptr[e + 1] - p->cell_ptr[e]), vtk_cell_nnode[t]);
    for (lidx j = p->cell_ptr[e]; j < p->cell_ptr[e + 1]; j++)
      CHECK(p->cell_conn[j] >= 0 && p->cell_conn[j] < p->nnode, PS_EINTERNAL,
            "vtk: cell %d refers to local node %d of %d", (int)e, (int)p->cell_conn[j],
            (int)p->nnode);
  }
  return 0;
}

int vtk_write_piece(const char *outdir, int frame, const vtk_piece *p)
{
  CHECK(frame >= 0, PS_EINTERNAL, "vtk: negative frame %d", frame);
  CALL(vtk_check_piece(p));
  int ascii = env_on(env()->vtk_ascii);
  int zlib = !ascii && vtk_zlib_on();

  char *dir = vtk_path("%s/frames", outdir, 0, 0);
  int rc = ps_mkdir_p(dir, 0);
  free(dir);
  if (rc) return rc;
  char *path = vtk_path("%s/frames/frame-%06d-r%04d.vtu", outdir, frame, p->rank);
  char *tmp = vtk_path("%s/frames/frame-%06d-r%04d.vtu.tmp", outdir, frame, p->rank);
  vtk_out o;
  rc = vtk_open(&o, tmp, path);
  if (rc) goto done;
  o.zlib = zlib;

  size_t nn = (size_t)p->nnode, nc = (size_t)p->ncell;
  size_t nconn = nc ? (size_t)(p->cell_ptr[nc] - p->cell_ptr[0]) : 0;
  vtk_out_printf(&o,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"%s\""
                 " header_type=\"UInt64\"%s>\n"
                 "  <UnstructuredGrid>\n"
                 "    <FieldData>\n",
                 vtk_host_little() ? "LittleEndian" : "BigEndian",
                 zlib ? " compressor=\"vtkZLibDataCompressor\"" : "");
  vtk_write_array(&o, ascii, "TimeValue", VTK_F64, 1, NULL, A_TIME, p, 1, 1);
  vtk_out_printf(&o,
                 "    </FieldData>\n"
                 "    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n"
                 "      <PointData Vectors=\"U\">\n", nn, nc);
  vtk_write_array(&o, ascii, "U", VTK_F64, 3, NULL, A_U, p, 3 * nn, 0);
  vtk_write_array(&o, ascii, "V", VTK_F64, 3, NULL, A_V, p, 3 * nn, 0);
  vtk_write_array(&o, ascii, "x", VTK_F64, 3, NULL, A_X, p, 3 * nn, 0);
  vtk_write_array(&o, ascii, "node_id", VTK_I64, 1, NULL, A_NODE_ID, p, nn, 0);
  vtk_out_printf(&o, "      </PointData>\n      <CellData Tensors=\"cauchy_stress\">\n");
  vtk_write_array(&o, ascii, "element_type", VTK_I32, 1, NULL, A_ETYPE, p, nc, 0);
  vtk_write_array(&o, ascii, "element_id", VTK_I64, 1, NULL, A_EID, p, nc, 0);
  vtk_write_array(&o, ascii, "rank", VTK_I32, 1, NULL, A_RANK, p, nc, 0);
  vtk_write_array(&o, ascii, "cauchy_stress", VTK_F64, 6, vtk_sym_names, A_STRESS, p, 6 * nc, 0);
  vtk_write_array(&o, ascii, "green_lagrange_strain", VTK_F64, 6, vtk_sym_names, A_STRAIN, p,
                  6 * nc, 0);
  vtk_write_array(&o, ascii, "wrinkle_fraction", VTK_F64, 3, vtk_wfrac_names, A_WFRAC, p, 3 * nc, 0);
  vtk_write_array(&o, ascii, "principal_stress", VTK_F64, 2, vtk_pstress_names, A_PSTRESS, p,
                  2 * nc, 0);
  vtk_out_printf(&o, "      </CellData>\n      <Points>\n");
  vtk_write_array(&o, ascii, "Points", VTK_F64, 3, NULL, A_POINTS, p, 3 * nn, 0);
  vtk_out_printf(&o, "      </Points>\n      <Cells>\n");
  /* cell_conn is read from cell_ptr[0] on, so a piece may point into a larger CSR. */
  vtk_piece shifted = *p;
  if (nc) shifted.cell_conn = p->cell_conn + p->cell_ptr[0];
  vtk_write_array(&o, ascii, "connectivity", VTK_I64, 1, NULL, A_CONN, &shifted, nconn, 0);
  vtk_write_array(&o, ascii, "offsets", VTK_I64, 1, NULL, A_OFFSETS, p, nc, 0);
  vtk_write_array(&o, ascii, "types", VTK_U8, 1, NULL, A_TYPES, p, nc, 0);
  vtk_out_printf(&o,
                 "      </Cells>\n"
                 "    </Piece>\n"
                 "  </UnstructuredGrid>\n"
                 "</VTKFile>\n");
  rc = vtk_close(&o, tmp, path);
done:
  free(path);
  free(tmp);
  return rc;
}

int vtk_write_pvtu(const char *outdir, int frame, int nranks)
{
  CHECK(frame >= 0 && nranks >= 1, PS_EINTERNAL, "vtk: bad frame %d or rank count %d", frame,
        nranks);
  char *dir = vtk_path("%s/frames", outdir, 0, 0);
  int rc = ps_mkdir_p(dir, 0);
  free(dir);
  if (rc) return rc;
  char *path = vtk_path("%s/frames/frame-%06d.pvtu", outdir, frame, 0);
  char *tmp = vtk_path("%s/frames/frame-%06d.pvtu.tmp", outdir, frame, 0);
  vtk_out o;
  rc = vtk_open(&o, tmp, path);
  if (rc) goto done;
  vtk_out_printf(&o,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"%s\""
                 " header_type=\"UInt64\">\n"
                 "  <PUnstructuredGrid GhostLevel=\"0\">\n"
                 "    <PPointData Vectors=\"U\">\n"
                 "      <PDataArray type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\"/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"V\" NumberOfComponents=\"3\"/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"x\" NumberOfComponents=\"3\"/>\n"
                 "      <PDataArray type=\"Int64\" Name=\"node_id\"/>\n"
                 "    </PPointData>\n"
                 "    <PCellData Tensors=\"cauchy_stress\">\n"
                 "      <PDataArray type=\"Int32\" Name=\"element_type\"/>\n"
                 "      <PDataArray type=\"Int64\" Name=\"element_id\"/>\n"
                 "      <PDataArray type=\"Int32\" Name=\"rank\"/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"cauchy_stress\" NumberOfComponents=\"6\"" VTK_SYM_COMPONENTS "/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"green_lagrange_strain\" NumberOfComponents=\"6\""
                 VTK_SYM_COMPONENTS "/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"wrinkle_fraction\" NumberOfComponents=\"3\""
                 " ComponentName0=\"taut\" ComponentName1=\"wrinkled\" ComponentName2=\"slack\"/>\n"
                 "      <PDataArray type=\"Float64\" Name=\"principal_stress\" NumberOfComponents=\"2\""
                 " ComponentName0=\"major\" ComponentName1=\"minor\"/>\n"
                 "    </PCellData>\n"
                 "    <PPoints>\n"
                 "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
                 "    </PPoints>\n",
                 vtk_host_little() ? "LittleEndian" : "BigEndian");
  for (int r = 0; r < nranks && !o.err; r++)
    vtk_out_printf(&o, "    <Piece Source=\"frame-%06d-r%04d.vtu\"/>\n", frame, r);
  vtk_out_printf(&o, "  </PUnstructuredGrid>\n</VTKFile>\n");
  rc = vtk_close(&o, tmp, path);
done:
  free(path);
  free(tmp);
  return rc;
}

int vtk_prune_pieces(const char *outdir, int first, int nranks)
{
  char *fdir = vtk_path("%s/frames", outdir, 0, 0);
  DIR *dir = opendir(fdir);
  int rc = 0;
  if (!dir) {
    if (errno != ENOENT) rc = ps_error(PS_EINPUT, "cannot read %s: %s", fdir, strerror(errno));
    free(fdir);
    return rc;
  }
  struct dirent *de;
  while (!rc && (de = readdir(dir))) {
    int f, r, n = 0;
    /* exactly frame-FFFFFF-rRRRR.vtu: the names vtk_write_piece gives */
    if (sscanf(de->d_name, "frame-%6d-r%4d.vtu%n", &f, &r, &n) != 2 || n != (int)strlen(de->d_name) ||
        strlen(de->d_name) != strlen("frame-000000-r0000.vtu") || f < first || r < nranks)
      continue;
    char *path = vtk_path("%s/frames/frame-%06d-r%04d.vtu", outdir, f, r);
    if (unlink(path) != 0 && errno != ENOENT)
      rc = ps_error(PS_EINPUT, "cannot remove %s, a frame piece of a run on more ranks: %s", path, strerror(errno));
    free(path);
  }
  closedir(dir);
  free(fdir);
  return rc;
}

int vtk_write_pvd(const char *outdir, int nframes, const real *times)
{
  CHECK(nframes >= 0 && (nframes == 0 || times), PS_EINTERNAL, "vtk: bad frame list (%d)",
        nframes);
  int rc = ps_mkdir_p(outdir, 0);
  if (rc) return rc;
  char *path = vtk_path("%s/run.pvd", outdir, 0, 0);
  char *tmp = vtk_path("%s/run.pvd.tmp", outdir, 0, 0);
  vtk_out o;
  rc = vtk_open(&o, tmp, path);
  if (rc) goto done;
  vtk_out_printf(&o,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"%s\">\n"
                 "  <Collection>\n",
                 vtk_host_little() ? "LittleEndian" : "BigEndian");
  for (int k = 0; k < nframes && !o.err; k++) {
    char tt[32];
    vtk_out_printf(&o,
                   "    <DataSet timestep=\"%s\" group=\"\" part=\"0\""
                   " file=\"frames/frame-%06d.pvtu\"/>\n",
                   ps_real_text(tt, vtk_frame_time(times[k])), k);
  }
  vtk_out_printf(&o, "  </Collection>\n</VTKFile>\n");
  rc = vtk_close(&o, tmp, path);
done:
  free(path);
  free(tmp);
  return rc;
}

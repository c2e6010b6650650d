/* deck.c: the Abaqus-style keyword deck reader (DESIGN §8; every keyword in docs/INPUT.md).
 *
 * One pass over the text, line by line, with no recursion and no line longer than
 * DECK_MAX_LINE. Each keyword is one row of deck_keywords: where it may appear, its
 * parameters, its data-line shape and its begin, data-line and end functions.
 * *INCLUDE, INPUT= pushes the named file on a stack of sources (at most DECK_MAX_INCLUDE
 * deep) and its lines continue the current keyword block; lines are counted globally across
 * files and each message maps its line back to file:line through
 * the list of segments (deck_loc). Definitions come before their use (nodes before the
 * elements and sets that name them, sets before the loads that use them), except that
 * sections find their element set and material when the model data ends (the first *STEP),
 * as Abaqus decks often put *MATERIAL after the sections. Node and element ids go through a hash map while reading
 * (O(1) lookups and duplicate checks); model_build_maps() runs once at the end.
 * Every error is "PATH:LINE: what is wrong and what to do" with PS_EINPUT; the partially
 * built model is destroyed on the way out. Up to DECK_MAX_ERRORS errors are gathered, one
 * message line each: after an error in a data line the reader goes on with the next line,
 * after one in a keyword line it skips that keyword's data lines, and errors in the model
 * data stop it where the model data ends (the steps would refer to what failed).
 */
#include "deck.h"
#include "error.h"
#include "kernel.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#define DECK_MAX_LINE 65536          /* characters per line, newline excluded */
#define DECK_MAX_BYTES ((size_t)INT_MAX) /* line numbers are int */
#define DECK_MAX_INCLUDE 16          /* *INCLUDE nesting: a file that includes itself stops here */
#define DECK_MAX_ERRORS 20           /* errors gathered before the reader gives up */
#define DECK_STOP (-1)               /* internal: the error is already noted, stop reading */
#define DECK_QUIET (-2)              /* internal: a failure that follows from one already noted */

/* ---- element types come from kernels/kernel.h (ELEM_*, kernel_nnode, kernel_name) ---- */
#define MAX_ELEM_NODES KERN_MAX_NODES
static int is_membrane(int t) { return kernel_is_membrane(t); }

/* Element names other meshers write for a surface, read as parasol's membranes (with one
 * warning per name and deck: no bending, no drilling, no reduced integration; docs/INPUT.md
 * "From gmsh"). */
static const struct { const char *name; int type, reduced; const char *what; } deck_aliases[] = {
  {"CPS3", ELEM_M3D3, 0, "a plane-stress triangle"}, {"S3", ELEM_M3D3, 0, "a shell triangle"},
  {"S3R", ELEM_M3D3, 1, "a shell triangle"}, {"STRI3", ELEM_M3D3, 0, "a thin-shell triangle"},
  {"CPS4", ELEM_M3D4, 0, "a plane-stress quadrilateral"}, {"CPS4R", ELEM_M3D4, 1, "a plane-stress quadrilateral"},
  {"S4", ELEM_M3D4, 0, "a shell quadrilateral"}, {"S4R", ELEM_M3D4, 1, "a shell quadrilateral"},
  {"M3D4R", ELEM_M3D4, 1, "a membrane quadrilateral"},
  {"S9R5", ELEM_M3D9, 1, "a 9-node thin-shell quadrilateral"},
  {"CPS6", ELEM_M3D6, 0, "a 6-node plane-stress triangle"}, {"STRI65", ELEM_M3D6, 0, "a 6-node thin-shell triangle"},
  {"S6", ELEM_M3D6, 0, "a 6-node shell triangle"},
  {"CPS8", ELEM_M3D8, 0, "an 8-node plane-stress quadrilateral"}, {"CPS8R", ELEM_M3D8, 1, "an 8-node plane-stress quadrilateral"},
  {"S8R", ELEM_M3D8, 1, "an 8-node shell quadrilateral"}, {"M3D8R", ELEM_M3D8, 1, "an 8-node membrane quadrilateral"},
};
#define NALIASES ((int)(sizeof deck_aliases / sizeof deck_aliases[0]))
/* Names parasol has no element for but a mesher writes beside the surface: what to do instead. */
static const struct { const char *name, *hint; } deck_no_element[] = {
  {"T3D3", "3-node line elements have no parasol element; gmsh writes each Physical Curve of a "
           "second-order mesh as T3D3: drop the Physical Curves (their nodes come as *NSET with "
           "Mesh.SaveGroupsOfNodes = 1 from Physical Surfaces or Points) or mesh cables as T3D2"},
};
#define NNOELEMENT ((int)(sizeof deck_no_element / sizeof deck_no_element[0]))

/* ---- keywords ---- */
enum {
  K_NONE = 0, K_HEADING, K_NODE, K_ELEMENT, K_NSET, K_ELSET, K_MATERIAL, K_ELASTIC, K_DENSITY,
  K_DAMPING, K_NOCOMP, K_MEMSEC, K_SOLSEC, K_MASS, K_BOUNDARY, K_IC, K_AMPLITUDE, K_STEP,
  K_ENDSTEP, K_DYNAMIC, K_STATIC, K_DLOAD, K_CLOAD, K_SOLVER, K_OUTPUT, K_NODEPRINT, K_INCLUDE,
  K_NODEFILE, K_ELFILE,
  K_SKIP /* not a keyword: the block of a keyword line that failed, its data lines skipped */
};
/* where a keyword may appear */
enum { W_MODEL = 1, W_STEP = 2, W_ANY = 3 };

#define NKEYWORDS K_SKIP

#define MAX_PARAMS 16
typedef struct { char name[64]; const char *value; int used; } param;

/* ---- id -> index hash map (ids are >= 1, so 0 marks an empty slot) ---- */
typedef struct { gidx *key, *val; size_t cap, n; } idmap;

static size_t idmap_hash(gidx k)
{
  uint64_t x = (uint64_t)k;
  x ^= x >> 33; x *= 0xff51afd7ed558ccdULL; x ^= x >> 33; x *= 0xc4ceb9fe1a85ec53ULL; x ^= x >> 33;
  return (size_t)x;
}

static gidx idmap_get(const idmap *h, gidx k)
{
  if (!h->cap) return -1;
  for (size_t i = idmap_hash(k) & (h->cap - 1);; i = (i + 1) & (h->cap - 1)) {
    if (h->key[i] == k) return h->val[i];
    if (h->key[i] == 0) return -1;
  }
}

static void idmap_insert(gidx *key, gidx *val, size_t cap, gidx k, gidx v)
{
  size_t i = idmap_hash(k) & (cap - 1);
  while (key[i]) i = (i + 1) & (cap - 1);
  key[i] = k; val[i] = v;
}

static void idmap_put(idmap *h, gidx k, gidx v)
{
  if (2 * (h->n + 1) > h->cap) {
    size_t cap = h->cap ? 2 * h->cap : 1024;
    gidx *key = ps_calloc(cap, sizeof *key), *val = ps_malloc(cap * sizeof *val);
    for (size_t i = 0; i < h->cap; i++)
      if (h->key[i]) idmap_insert(key, val, cap, h->key[i], h->val[i]);
    free(h->key); free(h->val);
    h->key = key; h->val = val; h->cap = cap;
  }
  idmap_insert(h->key, h->val, h->cap, k, v);
  h->n++;
}

static void idmap_free(idmap *h) { free(h->key); free(h->val); memset(h, 0, sizeof *h); }

/* Room for item n of an array that holds n items: capacity 16, then doubling at powers of
 * two, so no capacity needs to be stored beside the model's counts. */
static void *grow(void *p, size_t n, size_t size)
{
  if (!p) return ps_malloc(16 * size);
  if (n >= 16 && (n & (n - 1)) == 0) return ps_realloc(p, 2 * n * size);
  return p;
}
#define PUSH(arr, n) ((arr) = grow((arr), (size_t)(n), sizeof *(arr)))
/* A zeroed item named nm at the end of arr (n items, a model array with a name field); its index. */
#define PUSH_NAMED(arr, n, nm) (PUSH(arr, n), memset(&(arr)[n], 0, sizeof (arr)[0]), \
                                snprintf((arr)[n].name, sizeof (arr)[n].name, "%s", (nm)), (n)++)

/* ---- reader state ---- */
typedef struct { char elset[MODEL_NAME_LEN], mat[MODEL_NAME_LEN]; } section_names;
typedef struct { int elset; real sigma; int line; } stress_ic;

/* A source being read: the deck itself (buf not owned) or an *INCLUDE'd file. */
typedef struct { const char *buf; char *owned; size_t len, pos; int line, file; } deck_src;
/* Global lines after gline0 are lines line0 + 1, line0 + 2, ... of file `file`. */
typedef struct { int gline0, line0, file; } deck_seg;

typedef struct deck {
  const char *path;         /* the deck (files[0]) */
  model *m;
  int line;                 /* current line, counted across all files (deck_loc maps it back) */
  char **files; int nfile;  /* file names for messages; [0] is path, the others owned */
  deck_seg *segs; int nseg;
  deck_src src[DECK_MAX_INCLUDE + 1]; int depth;
  char *errs; size_t errs_len; int nerr; /* the messages gathered, '\n' between them */
  int elem_skip;            /* skip the continuation lines of an element line that failed */
  int block_nerr;           /* errors (and quiet failures) before the current keyword block */
  int nquiet;               /* failures not reported: an undefined id after ids were lost */
  int lost_nodes, lost_elems; /* a *NODE / *ELEMENT line failed: its ids are missing, and a later
                             * "not defined" for one would only repeat that error */
  int file_freq;            /* *NODE FILE / *EL FILE already set the frames of this scope */
  unsigned char warned[NALIASES];
  char *buf;                /* copy of the current line, tokenized in place */
  char **field; int nfield; int trailing_comma;
  param prm[MAX_PARAMS]; int nprm;

  int kw, kw_line, ndata;   /* current keyword block */
  int nkeywords;            /* keywords seen */
  int model_done;           /* model data closed (first *STEP or end) */
  int in_step, step_line;   /* inside *STEP ... *END STEP */

  /* block state */
  int etype, elset;         /* *ELEMENT */
  int nset;                 /* *NODE NSET= */
  int set, set_is_elem, generate, set_new; /* *NSET / *ELSET */
  int mat;                  /* current *MATERIAL, -1 outside one */
  int amp;                  /* current *AMPLITUDE */
  real amp_t; int amp_have_t; /* a time waiting for its value */
  int ic_stress;            /* *INITIAL CONDITIONS TYPE= */
  int load_amp;             /* *CLOAD / *DLOAD AMPLITUDE= */
  gidx pend[1 + MAX_ELEM_NODES]; int npend, pend_line; /* element line continued */

  idmap nodes, elems;
  idmap elem_sets;          /* element index + 1 -> its internal set "@ID" */
  int *node_line, *elem_line;
  size_t eind_cap;
  unsigned char *mark; size_t nmark;
  section_names *secnames;
  stress_ic *ics; int nic;
} deck;

/* ---- the keyword table: one row per keyword ----
 * A keyword line runs check_params against the row's parameters, then kw_begin: the row's
 * begin. Each data line is judged by the row's data-line shape, then split at commas and
 * given to the row's data handler; when the next keyword line (or the end of the deck) ends
 * the block, block_end checks the count of data lines against the shape and runs the row's
 * end. NULL: nothing to do at that point. */
enum {
  DATA_ANY = 0,  /* any number of data lines, none too */
  DATA_SOME,     /* at least one: "*KW has no data lines" */
  DATA_ONE,      /* exactly one: "*KW needs exactly one data line (FORM), found 0" */
  DATA_NONE,     /* none: "*KW takes no data lines" */
  DATA_TEXT      /* any number, each taken whole (commas and all) as field[0] */
};
enum {
  KW_MATERIAL_OPTION = 1,  /* follows a *MATERIAL or another option of it; other keywords end the material */
  KW_END_AFTER_ERRORS = 2, /* its end runs after errors in its block too (to release the block's state) */
  KW_IN_BLOCK = 4          /* does not end the current block (*INCLUDE: the file may hold its data lines) */
};
#define KW_MAX_PARAMS 13  /* *SOLVER has the most (13) */
typedef struct {
  const char *name;
  int where;                         /* W_MODEL, W_STEP, W_ANY */
  int data;                          /* DATA_*: the data-line shape */
  const char *form;                  /* DATA_ONE: the data line's form, for the message */
  int flags;                         /* KW_* */
  int (*begin)(deck *d), (*line)(deck *d), (*end)(deck *d);
  const char *params[KW_MAX_PARAMS]; /* accepted parameter names; a trailing '!' marks a flag (no value) */
} keyword_def;

static int begin_node(deck *d), begin_element(deck *d), begin_set(deck *d), begin_material(deck *d),
  begin_material_option(deck *d), begin_elastic(deck *d), begin_damping(deck *d), begin_nocomp(deck *d),
  begin_section(deck *d), begin_ic(deck *d), begin_amplitude(deck *d), begin_step(deck *d),
  begin_endstep(deck *d), begin_procedure(deck *d), begin_load(deck *d), begin_solver(deck *d),
  begin_output(deck *d), begin_filefreq(deck *d), begin_nodeprint(deck *d), begin_include(deck *d);
static int data_heading(deck *d), data_node(deck *d), data_element(deck *d), data_set(deck *d),
  data_elastic(deck *d), data_density(deck *d), data_section(deck *d), data_boundary(deck *d),
  data_ic(deck *d), data_amplitude(deck *d), data_procedure(deck *d), data_dload(deck *d),
  data_cload(deck *d), data_nodeprint(deck *d), data_filevars(deck *d);
static int end_node(deck *d), end_element(deck *d), end_set(deck *d), end_amplitude(deck *d);

#define MATOPT KW_MATERIAL_OPTION
static const keyword_def deck_keywords[] = {
  /* name, where, data-line shape, its form (DATA_ONE), flags, begin, data line, end, parameters */
  [K_HEADING]   = {"HEADING", W_MODEL, DATA_TEXT, NULL, 0, NULL, data_heading, NULL, {0}},
  [K_NODE]      = {"NODE", W_MODEL, DATA_ANY, NULL, 0, begin_node, data_node, end_node, {"NSET"}},
  [K_ELEMENT]   = {"ELEMENT", W_MODEL, DATA_ANY, NULL, 0, begin_element, data_element, end_element, {"TYPE", "ELSET"}},
  [K_NSET]      = {"NSET", W_MODEL, DATA_ANY, NULL, KW_END_AFTER_ERRORS, begin_set, data_set, end_set,
                   {"NSET", "GENERATE!"}},
  [K_ELSET]     = {"ELSET", W_MODEL, DATA_ANY, NULL, KW_END_AFTER_ERRORS, begin_set, data_set, end_set,
                   {"ELSET", "GENERATE!"}},
  [K_MATERIAL]  = {"MATERIAL", W_MODEL, DATA_NONE, NULL, 0, begin_material, NULL, NULL, {"NAME"}},
  [K_ELASTIC]   = {"ELASTIC", W_MODEL, DATA_ONE, "E, nu", MATOPT, begin_elastic, data_elastic, NULL, {"TYPE"}},
  [K_DENSITY]   = {"DENSITY", W_MODEL, DATA_ONE, "density", MATOPT, begin_material_option, data_density, NULL, {0}},
  [K_DAMPING]   = {"DAMPING", W_MODEL, DATA_NONE, NULL, MATOPT, begin_damping, NULL, NULL, {"ALPHA", "BETA", "HOURGLASS"}},
  [K_NOCOMP]    = {"NO COMPRESSION", W_MODEL, DATA_NONE, NULL, MATOPT, begin_nocomp, NULL, NULL, {0}},
  [K_MEMSEC]    = {"MEMBRANE SECTION", W_MODEL, DATA_ONE, "thickness", 0, begin_section, data_section, NULL,
                   {"ELSET", "MATERIAL"}},
  [K_SOLSEC]    = {"SOLID SECTION", W_MODEL, DATA_ONE, "area", 0, begin_section, data_section, NULL,
                   {"ELSET", "MATERIAL"}},
  [K_MASS]      = {"MASS", W_MODEL, DATA_ONE, "mass", 0, begin_section, data_section, NULL, {"ELSET"}},
  [K_BOUNDARY]  = {"BOUNDARY", W_ANY, DATA_SOME, NULL, 0, NULL, data_boundary, NULL, {0}},
  [K_IC]        = {"INITIAL CONDITIONS", W_MODEL, DATA_SOME, NULL, 0, begin_ic, data_ic, NULL, {"TYPE"}},
  [K_AMPLITUDE] = {"AMPLITUDE", W_ANY, DATA_ANY, NULL, 0, begin_amplitude, data_amplitude, end_amplitude, {"NAME"}},
  [K_STEP]      = {"STEP", W_MODEL, DATA_NONE, NULL, 0, begin_step, NULL, NULL, {"NLGEOM", "NAME", "INC"}},
  [K_ENDSTEP]   = {"END STEP", W_STEP, DATA_NONE, NULL, 0, begin_endstep, NULL, NULL, {0}},
  [K_DYNAMIC]   = {"DYNAMIC", W_STEP, DATA_ONE, "time increment, step time", 0, begin_procedure, data_procedure, NULL,
                   {"ALPHA", "DIRECT!", "ERROR TOL", "NEWTON TARGET"}},
  [K_STATIC]    = {"STATIC", W_STEP, DATA_ONE, "initial increment, step time", 0, begin_procedure, data_procedure, NULL,
                   {"DIRECT!"}},
  [K_DLOAD]     = {"DLOAD", W_STEP, DATA_SOME, NULL, 0, begin_load, data_dload, NULL, {"AMPLITUDE"}},
  [K_CLOAD]     = {"CLOAD", W_STEP, DATA_SOME, NULL, 0, begin_load, data_cload, NULL, {"AMPLITUDE"}},
  [K_SOLVER]    = {"SOLVER", W_ANY, DATA_NONE, NULL, 0, begin_solver, NULL, NULL,
                   {"NEWTON TOL", "MAX ITER", "GMRES TOL", "RESTART", "MAX GMRES", "PRECONDITIONER", "FORCING",
                    "PREDICTOR", "PRODUCT", "GLOBALIZATION", "TANGENT", "MASS", "KRYLOV"}},
  [K_OUTPUT]    = {"OUTPUT", W_ANY, DATA_NONE, NULL, 0, begin_output, NULL, NULL, {"FREQUENCY", "TIME INTERVAL"}},
  [K_NODEPRINT] = {"NODE PRINT", W_ANY, DATA_ONE, "U, RF or both", 0, begin_nodeprint, data_nodeprint, NULL,
                   {"NSET", "FREQUENCY", "TIME INTERVAL"}},
  [K_INCLUDE]   = {"INCLUDE", W_ANY, DATA_ANY, NULL, KW_IN_BLOCK, begin_include, NULL, NULL, {"INPUT"}},
  [K_NODEFILE]  = {"NODE FILE", W_ANY, DATA_ANY, NULL, 0, begin_filefreq, data_filevars, NULL, {"FREQUENCY", "OUTPUT"}},
  [K_ELFILE]    = {"EL FILE", W_ANY, DATA_ANY, NULL, 0, begin_filefreq, data_filevars, NULL, {"FREQUENCY", "OUTPUT"}},
};
#undef MATOPT

/* The file and its line of global line g (g >= 1). */
static void deck_loc(const deck *d, int g, int *file, int *line)
{
  int k = d->nseg - 1;
  while (k > 0 && d->segs[k].gline0 >= g) k--;
  *file = d->segs[k].file;
  *line = d->segs[k].line0 + (g - d->segs[k].gline0);
}

static void deck_seg_push(deck *d, int file, int line0)
{
  PUSH(d->segs, d->nseg);
  d->segs[d->nseg++] = (deck_seg){d->line, line0, file};
}

/* Global line g as a message names it from global line ref: "line 4" in the same file,
 * "mesh.inp:4" in another one. */
typedef struct { char s[600]; } loctxt;
static loctxt at_line(const deck *d, int g, int ref)
{
  loctxt t;
  int f, l, fr, lr;
  deck_loc(d, g, &f, &l);
  deck_loc(d, ref, &fr, &lr);
  if (f == fr) snprintf(t.s, sizeof t.s, "line %d", l);
  else snprintf(t.s, sizeof t.s, "%.500s:%d", d->files[f], l);
  return t;
}

static int derr(deck *d, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int derr(deck *d, int line, const char *fmt, ...)
{
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (line > 0) {
    int f, l;
    deck_loc(d, line, &f, &l);
    return ps_error(PS_EINPUT, "%s:%d: %s", d->files[f], l, msg);
  }
  return ps_error(PS_EINPUT, "%s: %s", d->path, msg);
}
#define ERR(...) derr(d, d->line, __VA_ARGS__)

/* A warning that does not stop the reading: "parasol: warning: FILE:LINE: ..." on stderr
 * (the deck is read on rank 0 only, so it is printed once); dwarn_at names line `line` of
 * the deck, dwarn the line being read. */
static void dwarn_at(deck *d, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void dwarn_at(deck *d, int line, const char *fmt, ...)
{
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  int f, l;
  deck_loc(d, line, &f, &l);
  fprintf(stderr, "parasol: warning: %s:%d: %s\n", d->files[f], l, msg);
}
#define dwarn(d, ...) dwarn_at((d), (d)->line, __VA_ARGS__)

/* Keep the message of a failed call (rc from derr/ps_error, or DECK_STOP when it is
 * already kept). Returns 1 when the reader must stop: the error limit, or DECK_STOP. */
static int deck_note(deck *d, int rc)
{
  if (rc == DECK_STOP) return 1;
  if (rc == DECK_QUIET) { d->nquiet++; return 0; }
  const char *msg = ps_errmsg();
  size_t n = strlen(msg);
  d->errs = ps_realloc(d->errs, d->errs_len + n + 2);
  if (d->errs_len) d->errs[d->errs_len++] = '\n';
  memcpy(d->errs + d->errs_len, msg, n + 1);
  d->errs_len += n;
  d->nerr++;
  return rc != PS_EINPUT || d->nerr >= DECK_MAX_ERRORS;
}
/* Note the error of x and go on, or return DECK_STOP at the limit. */
#define NOTE(x) do { int dn_e_ = (x); if (dn_e_ && deck_note(d, dn_e_)) return DECK_STOP; } while (0)

static const char *kwname(int kw) { return deck_keywords[kw].name; }
static int is_blank(int c) { return c == ' ' || c == '\t'; }

static char *trim(char *s)
{
  while (is_blank(*s)) s++;
  char *e = s + strlen(s);
  while (e > s && is_blank(e[-1])) *--e = '\0';
  return s;
}

/* Upper-case in place and collapse runs of blanks into one space ("NODE  print" -> "NODE PRINT"). */
static void normalize(char *s)
{
  char *w = s;
  for (char *r = s; *r; r++) {
    if (is_blank(*r)) { if (w > s && w[-1] != ' ') *w++ = ' '; }
    else *w++ = (char)toupper((unsigned char)*r);
  }
  if (w > s && w[-1] == ' ') w--;
  *w = '\0';
}

/* Split d->buf at commas into trimmed fields; a trailing comma ends the line without a field. */
static void split_fields(deck *d, char *s)
{
  d->nfield = 0;
  d->trailing_comma = 0;
  for (;;) {
    char *c = strchr(s, ',');
    if (c) *c = '\0';
    d->field[d->nfield++] = trim(s);
    if (!c) break;
    s = c + 1;
  }
  if (d->nfield > 1 && d->field[d->nfield - 1][0] == '\0') { d->nfield--; d->trailing_comma = 1; }
}

/* ---- values ---- */
static int parse_real(deck *d, const char *s, const char *what, real *out)
{
  if (!*s) return ERR("%s is missing (empty field)", what);
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end) return ERR("%s '%.40s' is not a number", what, s);
  if (isnan(v)) return ERR("%s is NaN; give a finite number", what);
  if (isinf(v)) return ERR("%s '%.40s' is infinite or overflows a double; give a finite number", what, s);
  if (errno == ERANGE && fabs(v) >= 1.0) return ERR("%s '%.40s' overflows a double", what, s);
  *out = v;
  return 0;
}

static int parse_int64(deck *d, const char *s, const char *what, gidx lo, gidx hi, gidx *out)
{
  if (!*s) return ERR("%s is missing (empty field)", what);
  char *end;
  errno = 0;
  long long v = strtoll(s, &end, 10);
  if (end == s || *end) return ERR("%s '%.40s' is not an integer", what, s);
  if (errno == ERANGE) return ERR("%s '%.40s' does not fit in 64 bits", what, s);
  if (v < lo || v > hi) {
    if (lo == 1 && hi == INT64_MAX) return ERR("%s %lld is out of range: ids start at 1", what, v);
    return ERR("%s %lld is out of range %lld..%lld", what, v, (long long)lo, (long long)hi);
  }
  *out = (gidx)v;
  return 0;
}

static int parse_id(deck *d, const char *s, const char *what, gidx *out)
{
  return parse_int64(d, s, what, 1, INT64_MAX, out);
}

static int parse_int(deck *d, const char *s, const char *what, int lo, int hi, int *out)
{
  gidx v = 0;
  CALL(parse_int64(d, s, what, lo, hi, &v));
  *out = (int)v;
  return 0;
}

/* A name starts with a letter or '_' and holds letters, digits and "_-."; anything starting
 * with a digit or sign is an id. Names become file names (history-NAME.csv), hence the rule. */
static int looks_like_name(const char *s) { return isalpha((unsigned char)*s) || *s == '_'; }

static int check_name(deck *d, const char *s, const char *what)
{
  if (!*s) return ERR("%s is empty", what);
  if (strlen(s) >= MODEL_NAME_LEN) return ERR("%s '%.40s...' is longer than %d characters", what, s, MODEL_NAME_LEN - 1);
  if (!looks_like_name(s)) return ERR("%s '%.40s' must start with a letter or '_'", what, s);
  for (const char *p = s; *p; p++)
    if (!isalnum((unsigned char)*p) && *p != '_' && *p != '-' && *p != '.')
      return ERR("%s '%.40s' contains '%c'; use letters, digits, '_', '-' and '.'", what, s, *p);
  return 0;
}

static const char *param_get(deck *d, const char *name)
{
  for (int i = 0; i < d->nprm; i++)
    if (strcmp(d->prm[i].name, name) == 0) return d->prm[i].value ? d->prm[i].value : "";
  return NULL;
}

static int param_need(deck *d, const char *name, const char **out)
{
  const char *v = param_get(d, name);
  if (!v) return ERR("*%s needs the parameter %s=", kwname(d->kw), name);
  *out = v;
  return 0;
}

/* ---- model building blocks ---- */
static void mark_fit(deck *d, size_t n)
{
  if (n <= d->nmark) return;
  size_t cap = d->nmark ? d->nmark : 1024;
  while (cap < n) cap *= 2;
  d->mark = ps_realloc(d->mark, cap);
  memset(d->mark + d->nmark, 0, cap - d->nmark);
  d->nmark = cap;
}

static void set_push(set *s, gidx idx)
{
  PUSH(s->idx, s->n);
  s->idx[s->n++] = idx;
}

static int set_create(deck *d, int elem, const char *name)
{
  model *m = d->m;
  set **sets = elem ? &m->elsets : &m->nsets;
  int *n = elem ? &m->nelset : &m->nnset;
  return PUSH_NAMED(*sets, *n, name);
}

static int set_find_or_create(deck *d, int elem, const char *name, int *created)
{
  int i = elem ? model_find_elset(d->m, name) : model_find_nset(d->m, name);
  *created = i < 0;
  return i >= 0 ? i : set_create(d, elem, name);
}

static gidx node_ref(deck *d, const char *s, const char *what, gidx *id_out)
{
  gidx id;
  CALL(parse_id(d, s, what, &id));
  gidx i = idmap_get(&d->nodes, id);
  if (i < 0 && d->lost_nodes) return DECK_QUIET;
  if (i < 0) return ERR("%s %lld is not defined: no *NODE before this line defines it", what, (long long)id);
  *id_out = i;
  return 0;
}

/* A node or a node set in a data field: *list receives node indices (a single one points
 * into *one). */
static int nodes_of(deck *d, const char *s, const gidx **list, gidx *n, gidx *one)
{
  if (looks_like_name(s)) {
    int k = model_find_nset(d->m, s);
    if (k < 0) return ERR("node set '%.79s' is not defined: no *NSET or *NODE, NSET= before this line defines it", s);
    *list = d->m->nsets[k].idx; *n = d->m->nsets[k].n;
    return 0;
  }
  CALL(node_ref(d, s, "node", one));
  *list = one; *n = 1;
  return 0;
}

/* An element set name or a single element id (an internal set "@ID" is made for it). */
static int elset_of(deck *d, const char *s, int *out)
{
  if (looks_like_name(s)) {
    int k = model_find_elset(d->m, s);
    if (k < 0) return ERR("element set '%.79s' is not defined: no *ELSET or *ELEMENT, ELSET= defines it", s);
    *out = k;
    return 0;
  }
  gidx id;
  CALL(parse_id(d, s, "element", &id));
  gidx e = idmap_get(&d->elems, id);
  if (e < 0 && d->lost_elems) return DECK_QUIET;
  if (e < 0) return ERR("element %lld is not defined: no *ELEMENT defines it", (long long)id);
  /* a hash from element to its internal set keeps element-by-element *DLOAD lines O(1) */
  gidx k = idmap_get(&d->elem_sets, e + 1);
  if (k < 0) {
    char name[MODEL_NAME_LEN];
    snprintf(name, sizeof name, "@%lld", (long long)id);
    k = set_create(d, 1, name);
    set_push(&d->m->elsets[k], e);
    idmap_put(&d->elem_sets, e + 1, k);
  }
  *out = (int)k;
  return 0;
}

static step *cur_step(deck *d) { return &d->m->steps[d->m->nstep - 1]; }

/* ---- geometry checks of one element (reference configuration) ----
 * Scale-free: coordinates are taken relative to the first node over their largest
 * difference before anything is squared, so a mesh in nanometres or 1e200 m is judged by
 * its shape alone (squares of 1e-170 would underflow to "zero area"). */
static real dist2(const real *a, const real *b)
{
  real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

static int check_element_geometry(deck *d, gidx id, int type, const gidx *nd)
{
  const real *X = d->m->X;
  int nn = kernel_nnode(type);
  for (int a = 0; a < nn; a++)
    for (int b = a + 1; b < nn; b++)
      if (nd[a] == nd[b])
        return ERR("element %lld uses node %lld twice (positions %d and %d); an element needs distinct nodes",
                   (long long)id, (long long)d->m->node_id[nd[a]], a + 1, b + 1);
  if (type == ELEM_MASS) return 0;
  if (type == ELEM_T3D2) {
    const real *p = X + 3 * nd[0], *q = X + 3 * nd[1];
    real big = 0;
    for (int i = 0; i < 3; i++) big = fmax(big, fmax(fabs(p[i]), fabs(q[i])));
    real ps[3], qs[3];
    for (int i = 0; i < 3; i++) { ps[i] = big > 0 ? p[i] / big : 0; qs[i] = big > 0 ? q[i] / big : 0; }
    real L = sqrt(dist2(ps, qs));
    real scale = sqrt(dist2(ps, (real[3]){0, 0, 0})) + sqrt(dist2(qs, (real[3]){0, 0, 0}));
    if (L <= 1e-13 * scale || L == 0)
      return ERR("element %lld has zero length: nodes %lld and %lld are at the same point",
                 (long long)id, (long long)d->m->node_id[nd[0]], (long long)d->m->node_id[nd[1]]);
    return 0;
  }
  real y[3 * KERN_MAX_NODES], Xe[3 * KERN_MAX_NODES], L = 0;
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) {
      Xe[3 * a + i] = X[3 * nd[a] + i];
      L = fmax(L, fabs(Xe[3 * a + i] - Xe[i]));
    }
  if (!isfinite(L)) L = 0;   /* coordinates whose differences overflow: judged degenerate */
  for (int a = 0; a < nn; a++)
    for (int i = 0; i < 3; i++) y[3 * a + i] = L > 0 ? (Xe[3 * a + i] - Xe[i]) / L : 0;
  real size2 = 0;
  for (int a = 0; a < nn; a++)
    for (int b = a + 1; b < nn; b++) { real s = dist2(y + 3 * a, y + 3 * b); if (s > size2) size2 = s; }
  for (int a = 0; a < nn; a++)
    for (int b = a + 1; b < nn; b++)
      if (dist2(y + 3 * a, y + 3 * b) <= 1e-20 * size2 || size2 == 0)
        return ERR("element %lld is degenerate: nodes %lld and %lld are at the same point",
                   (long long)id, (long long)d->m->node_id[nd[a]], (long long)d->m->node_id[nd[b]]);
  /* area vector: triangle (x2-x1)x(x3-x1); quadrilateral (x3-x1)x(x4-x2), both = 2 area */
  const real *p0 = y, *p1 = y + 3, *p2 = y + 6;
  const real *p3 = type == ELEM_M3D3 ? p0 : y + 9;
  real u[3], v[3];
  for (int i = 0; i < 3; i++) {
    u[i] = type == ELEM_M3D3 ? p1[i] - p0[i] : p2[i] - p0[i];
    v[i] = type == ELEM_M3D3 ? p2[i] - p0[i] : p3[i] - p1[i];
  }
  real c0 = u[1] * v[2] - u[2] * v[1], c1 = u[2] * v[0] - u[0] * v[2], c2 = u[0] * v[1] - u[1] * v[0];
  if (sqrt(c0 * c0 + c1 * c1 + c2 * c2) <= 1e-10 * size2)
    return ERR("element %lld has zero area: its corner nodes are collinear", (long long)id);
  /* the Jacobian at every Gauss point and node: a fold or a re-entrant corner passes the
   * area test above (one cross product of the diagonals) but gives wrong answers */
  int where = 0;
  if (kernel_jacobian_check_elem(type, Xe, &where) != KERN_OK) {
    if (where > 0)
      return ERR("element %lld is folded: its Jacobian is not positive at Gauss point %d (the node order "
                 "crosses itself or a node lies on the wrong side; a %s lists its corners around the edge)",
                 (long long)id, where, kernel_name(type));
    if (where < 0)
      return ERR("element %lld is not convex: its Jacobian is negative at node %lld (a re-entrant corner or a "
                 "misplaced mid-side node)", (long long)id, (long long)d->m->node_id[nd[-where - 1]]);
    return ERR("element %lld has zero area: its corner nodes are collinear", (long long)id);
  }
  return 0;
}

/* ---- data lines, one function per keyword ---- */
/* x as ps_real_text writes it, by value (messages show the value the deck gave, not a rounding
 * that hides why it was refused) */
typedef struct { char s[32]; } realtxt;
static realtxt rtxt(real x)
{
  realtxt r;
  ps_real_text(r.s, x);
  return r;
}

static int need_fields(deck *d, int lo, int hi, const char *form)
{
  if (d->nfield < lo || d->nfield > hi)
    return ERR("*%s data line has %d value%s; expected %s", kwname(d->kw), d->nfield,
               d->nfield == 1 ? "" : "s", form);
  return 0;
}

static int data_node(deck *d)
{
  model *m = d->m;
  CALL(need_fields(d, 3, 4, "3 or 4: id, x, y[, z]"));
  gidx id;
  real x[3] = {0, 0, 0};   /* a 2-D mesher's line (id, x, y) puts the node at z = 0 */
  CALL(parse_id(d, d->field[0], "node id", &id));
  for (int i = 0; i < d->nfield - 1; i++) {
    static const char *what[3] = {"x", "y", "z"};
    CALL(parse_real(d, d->field[1 + i], what[i], &x[i]));
  }
  gidx prev = idmap_get(&d->nodes, id);
  if (prev >= 0) return ERR("node %lld is defined twice (first at %s); node ids must be unique",
                            (long long)id, at_line(d, d->node_line[prev], d->line).s);
  PUSH(m->node_id, m->nnode);
  m->X = grow(m->X, (size_t)m->nnode, 3 * sizeof *m->X);
  PUSH(d->node_line, m->nnode);
  m->node_id[m->nnode] = id;
  memcpy(m->X + 3 * m->nnode, x, sizeof x);
  d->node_line[m->nnode] = d->line;
  idmap_put(&d->nodes, id, m->nnode);
  if (d->nset >= 0) set_push(&m->nsets[d->nset], m->nnode);
  m->nnode++;
  return 0;
}

static int element_finish(deck *d)
{
  model *m = d->m;
  int nn = kernel_nnode(d->etype);
  gidx id = d->pend[0], nd[MAX_ELEM_NODES];
  for (int a = 0; a < nn; a++) nd[a] = d->pend[1 + a];
  d->npend = 0;
  gidx prev = idmap_get(&d->elems, id);
  if (prev >= 0) return ERR("element %lld is defined twice (first at %s); element ids must be unique",
                            (long long)id, at_line(d, d->elem_line[prev], d->line).s);
  CALL(check_element_geometry(d, id, d->etype, nd));
  gidx e = m->nelem;
  PUSH(m->elem_id, e); PUSH(m->etype, e); PUSH(m->esec, e); PUSH(m->sigma0, e); PUSH(d->elem_line, e);
  m->eptr = grow(m->eptr, (size_t)e + 1, sizeof *m->eptr);
  size_t need = (size_t)m->eptr[e] + (size_t)nn;
  if (need > d->eind_cap) {
    d->eind_cap = d->eind_cap ? 2 * d->eind_cap : 1024;
    if (d->eind_cap < need) d->eind_cap = need;
    m->eind = ps_realloc(m->eind, d->eind_cap * sizeof *m->eind);
  }
  m->elem_id[e] = id; m->etype[e] = d->etype; m->esec[e] = -1; m->sigma0[e] = 0;
  d->elem_line[e] = d->pend_line;
  memcpy(m->eind + m->eptr[e], nd, (size_t)nn * sizeof *nd);
  m->eptr[e + 1] = m->eptr[e] + nn;
  idmap_put(&d->elems, id, e);
  if (d->elset >= 0) set_push(&m->elsets[d->elset], e);
  m->nelem++;
  return 0;
}

static int data_element(deck *d)
{
  int nn = kernel_nnode(d->etype);
  if (d->npend == 0) d->pend_line = d->line;
  for (int f = 0; f < d->nfield; f++) {
    if (d->npend == 1 + nn)
      return ERR("element %lld of TYPE=%s has more than %d nodes", (long long)d->pend[0],
                 kernel_name(d->etype), nn);
    if (d->npend == 0) CALL(parse_id(d, d->field[f], "element id", &d->pend[0]));
    else {
      char what[64];
      snprintf(what, sizeof what, "element %lld node %d", (long long)d->pend[0], d->npend);
      gidx id, i;
      CALL(parse_id(d, d->field[f], what, &id));
      i = idmap_get(&d->nodes, id);
      if (i < 0 && d->lost_nodes) return DECK_QUIET;
      if (i < 0) return ERR("element %lld refers to node %lld, which no *NODE before this line defines",
                            (long long)d->pend[0], (long long)id);
      d->pend[d->npend] = i;
    }
    d->npend++;
  }
  if (d->npend == 1 + nn) return element_finish(d);
  if (d->trailing_comma) return 0; /* continued on the next line (Abaqus long element lines) */
  return ERR("element %lld of TYPE=%s needs %d nodes, got %d (end the line with ',' to continue it)",
             (long long)d->pend[0], kernel_name(d->etype), nn, d->npend - 1);
}

static void set_add_marked(deck *d, set *s, gidx idx)
{
  if (d->mark[idx]) return;
  d->mark[idx] = 1;
  set_push(s, idx);
}

/* GENERATE range: ids first..last by step that are defined. Walk the range or the defined
 * ids, whichever is shorter, so "1, 1e18, 1" cannot hang the reader. */
static int set_generate(deck *d, set *s, gidx first, gidx last, gidx inc)
{
  const idmap *h = d->set_is_elem ? &d->elems : &d->nodes;
  const gidx *ids = d->set_is_elem ? d->m->elem_id : d->m->node_id;
  gidx ndef = d->set_is_elem ? d->m->nelem : d->m->nnode, before = s->n;
  gidx count = (last - first) / inc + 1;
  if (count <= 2 * ndef + 16) {
    for (gidx k = 0; k < count; k++) {
      gidx i = idmap_get(h, first + k * inc);
      if (i >= 0) set_add_marked(d, s, i);
    }
  } else {
    gidx *hit = ps_malloc((size_t)ndef * sizeof *hit), nhit = 0;
    for (gidx i = 0; i < ndef; i++)
      if (ids[i] >= first && ids[i] <= last && (ids[i] - first) % inc == 0) hit[nhit++] = ids[i];
    /* ascending id order, as the range walk gives (shell sort: qsort would need no context either,
     * but this keeps the file free of callbacks) */
    for (gidx gap = nhit / 2; gap > 0; gap /= 2)
      for (gidx a = gap; a < nhit; a++)
        for (gidx b = a; b >= gap && hit[b - gap] > hit[b]; b -= gap) { gidx t = hit[b]; hit[b] = hit[b - gap]; hit[b - gap] = t; }
    for (gidx a = 0; a < nhit; a++) set_add_marked(d, s, idmap_get(h, hit[a]));
    free(hit);
  }
  if (s->n == before)
    return ERR("GENERATE range %lld..%lld step %lld matches no defined %s", (long long)first,
               (long long)last, (long long)inc, d->set_is_elem ? "element" : "node");
  return 0;
}

static int data_set(deck *d)
{
  model *m = d->m;
  set *s = d->set_is_elem ? &m->elsets[d->set] : &m->nsets[d->set];
  const char *kind = d->set_is_elem ? "element" : "node";
  if (d->generate) {
    CALL(need_fields(d, 2, 3, "first, last[, step]"));
    gidx first, last, inc = 1;
    CALL(parse_id(d, d->field[0], "GENERATE first", &first));
    CALL(parse_id(d, d->field[1], "GENERATE last", &last));
    if (d->nfield == 3) CALL(parse_id(d, d->field[2], "GENERATE step", &inc));
    if (last < first) return ERR("GENERATE last %lld is below first %lld", (long long)last, (long long)first);
    return set_generate(d, s, first, last, inc);
  }
  for (int f = 0; f < d->nfield; f++) {
    const char *v = d->field[f];
    if (looks_like_name(v)) {
      int k = d->set_is_elem ? model_find_elset(m, v) : model_find_nset(m, v);
      if (k < 0) return ERR("%s set '%.79s' is not defined before this line", kind, v);
      if (k == d->set) continue;
      const set *t = d->set_is_elem ? &m->elsets[k] : &m->nsets[k];
      for (gidx i = 0; i < t->n; i++) set_add_marked(d, s, t->idx[i]);
    } else {
      gidx id, i;
      CALL(parse_id(d, v, d->set_is_elem ? "element" : "node", &id));
      i = idmap_get(d->set_is_elem ? &d->elems : &d->nodes, id);
      if (i < 0 && (d->set_is_elem ? d->lost_elems : d->lost_nodes)) { d->nquiet++; continue; }
      if (i < 0) return ERR("%s %lld is not defined: no *%s before this line defines it", kind,
                            (long long)id, d->set_is_elem ? "ELEMENT" : "NODE");
      set_add_marked(d, s, i);
    }
  }
  return 0;
}

static material *cur_mat(deck *d) { return &d->m->mats[d->mat]; }

static int data_elastic(deck *d)
{
  cur_mat(d)->has_elastic = 1;   /* given, right or wrong: a bad line is one error, not two */
  CALL(need_fields(d, 2, 2, "2: E, nu"));
  real E, nu;
  CALL(parse_real(d, d->field[0], "Young's modulus E", &E));
  CALL(parse_real(d, d->field[1], "Poisson's ratio nu", &nu));
  if (E <= 0) return ERR("Young's modulus E = %s must be > 0", rtxt(E).s);
  if (nu <= -1 || nu > 0.5) return ERR("Poisson's ratio nu = %s must lie in (-1, 0.5]", rtxt(nu).s);
  cur_mat(d)->E = E; cur_mat(d)->nu = nu; cur_mat(d)->has_elastic = 1;
  return 0;
}

static int data_density(deck *d)
{
  CALL(need_fields(d, 1, 1, "1: density"));
  real rho;
  CALL(parse_real(d, d->field[0], "density", &rho));
  if (rho < 0) return ERR("density %s must be >= 0", rtxt(rho).s);
  cur_mat(d)->rho = rho;
  return 0;
}

static int data_section(deck *d)
{
  static const char *what[] = {"thickness", "cross-section area", "mass"};
  section *s = &d->m->secs[d->m->nsec - 1];
  CALL(need_fields(d, 1, 1, s->kind == SEC_MEMBRANE ? "1: thickness" : s->kind == SEC_SOLID ? "1: area" : "1: mass"));
  CALL(parse_real(d, d->field[0], what[s->kind], &s->value));
  if (s->kind == SEC_MASS ? s->value < 0 : s->value <= 0)
    return ERR("%s %s must be %s", what[s->kind], rtxt(s->value).s, s->kind == SEC_MASS ? ">= 0" : "> 0");
  return 0;
}

static int parse_dof(deck *d, const char *s, const char *what, int *dof)
{
  return parse_int(d, s, what, 1, 3, dof);
}

static void bc_push(bc **list, gidx *n, gidx node, int dof, real value)
{
  PUSH(*list, *n);
  (*list)[(*n)++] = (bc){node, dof, value};
}

static int data_boundary(deck *d)
{
  model *m = d->m;
  const gidx *nodes; gidx nn, one;
  CALL(need_fields(d, 2, 4, "node or node set, first dof[, last dof[, value]] or node, ENCASTRE|PINNED"));
  CALL(nodes_of(d, d->field[0], &nodes, &nn, &one));
  int first, last;
  real value = 0;
  if (d->nfield == 2 && (strcasecmp(d->field[1], "ENCASTRE") == 0 || strcasecmp(d->field[1], "PINNED") == 0)) {
    first = 1; last = 3;
  } else {
    CALL(parse_dof(d, d->field[1], "first dof", &first));
    last = first;
    if (d->nfield >= 3 && d->field[2][0]) CALL(parse_dof(d, d->field[2], "last dof", &last));
    if (last < first) return ERR("last dof %d is below first dof %d", last, first);
    if (d->nfield == 4) CALL(parse_real(d, d->field[3], "prescribed value", &value));
  }
  bc **list = d->in_step ? &cur_step(d)->bcs : &m->bcs;
  gidx *n = d->in_step ? &cur_step(d)->nbc : &m->nbc;
  for (gidx i = 0; i < nn; i++)
    for (int k = first; k <= last; k++) bc_push(list, n, nodes[i], k - 1, value);
  return 0;
}

static int data_cload(deck *d)
{
  const gidx *nodes; gidx nn, one;
  CALL(need_fields(d, 3, 3, "3: node or node set, dof, value"));
  CALL(nodes_of(d, d->field[0], &nodes, &nn, &one));
  int dof;
  real value;
  CALL(parse_dof(d, d->field[1], "dof", &dof));
  CALL(parse_real(d, d->field[2], "load", &value));
  step *st = cur_step(d);
  for (gidx i = 0; i < nn; i++) {
    PUSH(st->cloads, st->ncload);
    st->cloads[st->ncload++] = (cload){nodes[i], dof - 1, value, d->load_amp};
  }
  return 0;
}

static int data_dload(deck *d)
{
  model *m = d->m;
  CALL(need_fields(d, 3, 6, "elset, P, p | elset, GRAV, g, nx, ny, nz | elset, DRAG, c[, vx, vy, vz]"));
  dload L = {0, -1, 0, {0, 0, 0}, d->load_amp};
  CALL(elset_of(d, d->field[0], &L.elset));
  const char *lab = d->field[1];
  if (strcasecmp(lab, "P") == 0) {
    L.kind = DLOAD_P;
    CALL(need_fields(d, 3, 3, "3: elset, P, pressure"));
    CALL(parse_real(d, d->field[2], "pressure", &L.value));
  } else if (strcasecmp(lab, "GRAV") == 0) {
    L.kind = DLOAD_GRAV;
    CALL(need_fields(d, 6, 6, "6: elset, GRAV, g, nx, ny, nz"));
    CALL(parse_real(d, d->field[2], "gravity magnitude", &L.value));
    for (int i = 0; i < 3; i++) CALL(parse_real(d, d->field[3 + i], "gravity direction", &L.dir[i]));
    if (L.dir[0] == 0 && L.dir[1] == 0 && L.dir[2] == 0) return ERR("gravity direction (0, 0, 0) is zero; give nx, ny, nz");
  } else if (strcasecmp(lab, "DRAG") == 0) {
    L.kind = DLOAD_DRAG;
    if (d->nfield != 3 && d->nfield != 6) CALL(need_fields(d, 7, 6, "3 or 6: elset, DRAG, c[, vx, vy, vz]"));
    CALL(parse_real(d, d->field[2], "drag coefficient", &L.value));
    if (L.value < 0) return ERR("drag coefficient %s must be >= 0", rtxt(L.value).s);
    for (int i = 0; i < 3 && d->nfield == 6; i++) CALL(parse_real(d, d->field[3 + i], "air velocity", &L.dir[i]));
  } else {
    return ERR("unknown *DLOAD type '%.40s'; use P, GRAV or DRAG", lab);
  }
  const set *s = &m->elsets[L.elset];
  for (gidx i = 0; i < s->n; i++) {
    int t = m->etype[s->idx[i]];
    if (L.kind == DLOAD_P && !is_membrane(t))
      return ERR("*DLOAD P on element %lld of type %s: pressure acts on membranes (M3D3, M3D4, M3D9) only",
                 (long long)m->elem_id[s->idx[i]], kernel_name(t));
    if (L.kind == DLOAD_DRAG && t != ELEM_T3D2)
      return ERR("*DLOAD DRAG on element %lld of type %s: drag acts on T3D2 cables only",
                 (long long)m->elem_id[s->idx[i]], kernel_name(t));
  }
  step *st = cur_step(d);
  PUSH(st->dloads, st->ndload);
  st->dloads[st->ndload++] = L;
  return 0;
}

static int data_ic(deck *d)
{
  model *m = d->m;
  if (d->ic_stress) {
    CALL(need_fields(d, 2, 2, "2: element set or element, stress"));
    stress_ic ic = {-1, 0, d->line};
    CALL(elset_of(d, d->field[0], &ic.elset));
    CALL(parse_real(d, d->field[1], "prestress", &ic.sigma));
    PUSH(d->ics, d->nic);
    d->ics[d->nic++] = ic;
    return 0;
  }
  const gidx *nodes; gidx nn, one;
  CALL(need_fields(d, 3, 3, "3: node or node set, dof, velocity"));
  CALL(nodes_of(d, d->field[0], &nodes, &nn, &one));
  int dof;
  real v;
  CALL(parse_dof(d, d->field[1], "dof", &dof));
  CALL(parse_real(d, d->field[2], "velocity", &v));
  for (gidx i = 0; i < nn; i++) bc_push(&m->init_vel, &m->niv, nodes[i], dof - 1, v);
  return 0;
}

static int data_amplitude(deck *d)
{
  amplitude *a = &d->m->amps[d->amp];
  for (int f = 0; f < d->nfield; f++) {
    real v;
    CALL(parse_real(d, d->field[f], d->amp_have_t ? "amplitude value" : "amplitude time", &v));
    if (!d->amp_have_t) {
      if (a->n > 0 && v <= a->t[a->n - 1])
        return ERR("amplitude time %s does not increase (the previous time is %s); times must increase",
                   rtxt(v).s, rtxt(a->t[a->n - 1]).s);
      d->amp_t = v; d->amp_have_t = 1;
      continue;
    }
    PUSH(a->t, a->n); PUSH(a->a, a->n);
    a->t[a->n] = d->amp_t; a->a[a->n] = v; a->n++;
    d->amp_have_t = 0;
  }
  return 0;
}

/* Data line of *DYNAMIC / *STATIC: dt, T[, dt_min[, dt_max]] (Abaqus's order); the bounds are
 * for automatic increments only, so DIRECT takes two fields. */
static int data_procedure(deck *d)
{
  step *st = cur_step(d);
  CALL(need_fields(d, 2, st->direct ? 2 : 4,
                   st->direct ? "2 with DIRECT: time increment, step time"
                              : "2 to 4: initial increment, step time[, minimum increment[, maximum increment]]"));
  CALL(parse_real(d, d->field[0], "time increment", &st->dt));
  CALL(parse_real(d, d->field[1], "step time", &st->total));
  if (st->dt <= 0) return ERR("time increment %s must be > 0", rtxt(st->dt).s);
  if (st->total <= 0) return ERR("step time %s must be > 0", rtxt(st->total).s);
  if (st->dt > st->total) return ERR("time increment %s exceeds the step time %s", rtxt(st->dt).s, rtxt(st->total).s);
  if (d->nfield >= 3) {
    CALL(parse_real(d, d->field[2], "minimum increment", &st->dt_min));
    if (st->dt_min <= 0) return ERR("minimum increment %s must be > 0", rtxt(st->dt_min).s);
    if (st->dt_min > st->dt)
      return ERR("minimum increment %s exceeds the initial increment %s", rtxt(st->dt_min).s, rtxt(st->dt).s);
  }
  if (d->nfield >= 4) {
    CALL(parse_real(d, d->field[3], "maximum increment", &st->dt_max));
    if (st->dt_max < st->dt)
      return ERR("maximum increment %s is below the initial increment %s", rtxt(st->dt_max).s, rtxt(st->dt).s);
  }
  return 0;
}

/* Data line of *NODE PRINT: the variables, U (displacement) and RF (reaction force), each
 * at most once, in any order; the file's columns follow in the order U, RF. */
static int data_nodeprint(deck *d)
{
  model *m = d->m;
  node_print *p = d->in_step ? &cur_step(d)->prints[cur_step(d)->nprint - 1] : &m->prints[m->nprint - 1];
  int u = 0, rf = 0;
  for (int f = 0; f < d->nfield; f++) {
    int *w = strcasecmp(d->field[f], "U") == 0 ? &u : strcasecmp(d->field[f], "RF") == 0 ? &rf : NULL;
    if (!w) return ERR("*NODE PRINT variable '%.40s' is not supported; use U (displacement) and RF (reaction force)",
                       d->field[f]);
    if ((*w)++) return ERR("*NODE PRINT variable %s is listed twice", d->field[f]);
  }
  p->u = u; p->rf = rf;
  return 0;
}

/* Data lines of *NODE FILE / *EL FILE: CalculiX's variable names. They ask for frames; a
 * frame holds what docs/OUTPUT.md lists whichever of these are named. */
static int data_filevars(deck *d)
{
  static const char *node_vars[] = {"U", "V", "RF", NULL}, *el_vars[] = {"S", "E", NULL};
  const char **ok = d->kw == K_NODEFILE ? node_vars : el_vars;
  for (int f = 0; f < d->nfield; f++) {
    int k = 0;
    while (ok[k] && strcasecmp(ok[k], d->field[f]) != 0) k++;
    if (!ok[k])
      return ERR("*%s variable '%.40s' is not written by parasol; use %s (frames: docs/OUTPUT.md)", kwname(d->kw),
                 d->field[f], d->kw == K_NODEFILE ? "U, V or RF" : "S or E");
  }
  return 0;
}

/* The heading's lines, commas and all (DATA_TEXT: the whole line is d->field[0]). */
static int data_heading(deck *d)
{
  const char *raw = d->field[0];
  char *h = d->m->heading;
  size_t n = strlen(h);
  if (n && n + 1 < sizeof d->m->heading) h[n++] = ' ';
  snprintf(h + n, sizeof d->m->heading - n, "%s", raw);
  return 0;
}

/* The data line's fields (d->field) to its keyword's handler. */
static int data_line(deck *d)
{
  const keyword_def *k = &deck_keywords[d->kw];
  return k->line ? k->line(d) : 0;
}

/* ---- the end of a keyword block: counts and pending state ---- */
/* An error (or a quiet failure) in the current block's lines: the block is then not judged
 * as a whole (it would be "empty", "no data"). */
static int block_failed(const deck *d) { return d->nerr + d->nquiet > d->block_nerr; }

static int end_element(deck *d)
{
  const model *m = d->m;
  if (d->npend)
    return derr(d, d->pend_line, "element %lld of TYPE=%s needs %d nodes, got %d: the line ends with ',' but no continuation line follows",
                (long long)d->pend[0], kernel_name(d->etype), kernel_nnode(d->etype), d->npend - 1);
  if (d->elset >= 0 && m->elsets[d->elset].n == 0)
    return derr(d, d->kw_line, "element set '%s' is empty: this *ELEMENT block has no data lines", m->elsets[d->elset].name);
  return 0;
}

static int end_node(deck *d)
{
  const model *m = d->m;
  if (d->nset >= 0 && m->nsets[d->nset].n == 0)
    return derr(d, d->kw_line, "node set '%s' is empty: this *NODE block has no data lines", m->nsets[d->nset].name);
  return 0;
}

/* Runs after errors in the block too (KW_END_AFTER_ERRORS): it clears begin_set's marks. */
static int end_set(deck *d)
{
  model *m = d->m;
  set *s = d->set_is_elem ? &m->elsets[d->set] : &m->nsets[d->set];
  for (gidx i = 0; i < s->n; i++) d->mark[s->idx[i]] = 0;
  if (s->n == 0 && !block_failed(d))
    return derr(d, d->kw_line, "%s set '%s' is empty; give at least one member", d->set_is_elem ? "element" : "node", s->name);
  return 0;
}

static int end_amplitude(deck *d)
{
  const model *m = d->m;
  if (d->amp_have_t) return derr(d, d->kw_line, "amplitude '%s' ends with a time that has no value; give t, a pairs", m->amps[d->amp].name);
  if (m->amps[d->amp].n == 0) return derr(d, d->kw_line, "amplitude '%s' has no points; give t, a pairs", m->amps[d->amp].name);
  return 0;
}

/* The block's data-line count against its keyword's shape, then the keyword's end. */
static int block_end(deck *d)
{
  const keyword_def *k = &deck_keywords[d->kw];
  const int failed = block_failed(d);
  if (failed && !(k->flags & KW_END_AFTER_ERRORS)) return 0;
  if (!failed && k->data == DATA_ONE && d->ndata != 1)
    return derr(d, d->kw_line, "*%s needs exactly one data line (%s), found %d", k->name, k->form, d->ndata);
  if (!failed && k->data == DATA_SOME && d->ndata == 0) return derr(d, d->kw_line, "*%s has no data lines", k->name);
  return k->end ? k->end(d) : 0;
}

/* ---- the end of the model data: sections, prestress, global checks ---- */
static const char *section_for(int t)
{
  return is_membrane(t) ? "*MEMBRANE SECTION" : t == ELEM_T3D2 ? "*SOLID SECTION" : "*MASS";
}

/* Elements no section covers: one message per element set (the first one, in the order
 * sets were made, that holds the element), so a mesher's set of 500 line elements is one
 * line, not 500; an element in no set gets its own. */
static int unsectioned_report(deck *d)
{
  model *m = d->m;
  int *eset = ps_malloc((size_t)m->nelem * sizeof *eset);
  unsigned char *done = ps_calloc((size_t)m->nelset + 1, 1);
  for (gidx e = 0; e < m->nelem; e++) eset[e] = -1;
  for (int k = 0; k < m->nelset; k++) {
    if (m->elsets[k].name[0] == '@') continue;
    for (gidx i = 0; i < m->elsets[k].n; i++)
      if (eset[m->elsets[k].idx[i]] < 0) eset[m->elsets[k].idx[i]] = k;
  }
  int rc = 0;
  for (gidx e = 0; e < m->nelem && !rc; e++) {
    if (m->esec[e] >= 0) continue;
    int t = m->etype[e], k = eset[e];
    if (k < 0) {
      rc = deck_note(d, derr(d, d->elem_line[e], "element %lld (TYPE=%s) has no section: put it in an element set that a %s names",
                                (long long)m->elem_id[e], kernel_name(t), section_for(t)));
      continue;
    }
    if (done[k]) continue;
    done[k] = 1;
    gidx n = 0;
    for (gidx i = 0; i < m->elsets[k].n; i++) {
      gidx f = m->elsets[k].idx[i];
      n += m->esec[f] < 0 && eset[f] == k;
    }
    /* the other sets that hold the first one: a mesher names a group in a set of its own */
    char also[256] = "";
    for (int j = k + 1; j < m->nelset; j++) {
      if (m->elsets[j].name[0] == '@') continue;
      for (gidx i = 0; i < m->elsets[j].n; i++)
        if (m->elsets[j].idx[i] == e) {
          size_t l = strlen(also);
          snprintf(also + l, sizeof also - l, "%s'%.60s'", l ? ", " : "", m->elsets[j].name);
          break;
        }
    }
    char alsotxt[300] = "";
    if (also[0]) snprintf(alsotxt, sizeof alsotxt, ", also in %s", also);
    const char *hint = t == ELEM_T3D2
      ? "; gmsh writes each Physical Curve as T3D2 line elements: drop the curve from the Physical groups, or give it a "
        "section (fixed at every node, a cable adds nothing; docs/INPUT.md \"From gmsh\")" : "";
    rc = deck_note(d, derr(d, d->elem_line[e], "element set '%s' (%lld %s element%s from element %lld%s) has no section: give it a %s%s",
                              m->elsets[k].name, (long long)n, kernel_name(t), n == 1 ? "" : "s",
                              (long long)m->elem_id[e], alsotxt, section_for(t), hint));
  }
  free(eset);
  free(done);
  return rc ? DECK_STOP : 0;
}

/* Sections find their sets and materials, every element one section, prestress. Every error
 * is noted; with any error in the model data (here or before) the reading stops: DECK_STOP. */
static int model_finish(deck *d)
{
  model *m = d->m;
  d->model_done = 1;
  if (m->nnode == 0 && !d->nerr) NOTE(derr(d, 0, "the deck defines no nodes: add a *NODE block before the first *STEP"));
  if (m->nelem == 0 && !d->nerr) NOTE(derr(d, 0, "the deck defines no elements: add an *ELEMENT block before the first *STEP"));
  static const char *secname[] = {"*MEMBRANE SECTION", "*SOLID SECTION", "*MASS"};
  for (int k = 0; k < m->nsec; k++) {
    section *s = &m->secs[k];
    int line = s->line;
    s->elset = model_find_elset(m, d->secnames[k].elset);
    if (s->elset < 0) {
      NOTE(derr(d, line, "%s refers to element set '%s', which no *ELSET or *ELEMENT, ELSET= defines",
                secname[s->kind], d->secnames[k].elset));
      continue;
    }
    if (s->kind != SEC_MASS) {
      s->material = model_find_material(m, d->secnames[k].mat);
      if (s->material < 0)
        NOTE(derr(d, line, "%s refers to material '%s', which no *MATERIAL defines", secname[s->kind], d->secnames[k].mat));
      else if (!m->mats[s->material].has_elastic)
        NOTE(derr(d, line, "material '%s' used by this %s has no *ELASTIC (E, nu)", m->mats[s->material].name, secname[s->kind]));
    }
    const set *es = &m->elsets[s->elset];
    int told = 0;   /* one message per section */
    gidx not_q4 = 0;   /* membranes other than M3D4, for HOURGLASS= below */
    int not_q4_type = -1;
    for (gidx i = 0; i < es->n; i++) {
      gidx e = es->idx[i];
      int t = m->etype[e];
      int ok = s->kind == SEC_MEMBRANE ? is_membrane(t) : s->kind == SEC_SOLID ? t == ELEM_T3D2 : t == ELEM_MASS;
      if (ok && s->kind == SEC_MEMBRANE && t != ELEM_M3D4) { not_q4++; not_q4_type = t; }
      if (!ok) {
        if (!told++)
          NOTE(derr(d, line, "%s covers element %lld of type %s; use %s for it", secname[s->kind],
                    (long long)m->elem_id[e], kernel_name(t), section_for(t)));
      } else if (m->esec[e] >= 0) {
        if (!told++)
          NOTE(derr(d, line, "element %lld is already covered by the section at %s; each element needs exactly one section",
                    (long long)m->elem_id[e], at_line(d, m->secs[m->esec[e]].line, line).s));
      } else {
        m->esec[e] = k;
      }
    }
    /* HOURGLASS= damps the M3D4's mode only: say so where a section gives it to others */
    if (not_q4 > 0 && s->material >= 0 && m->mats[s->material].damping_hourglass > 0)
      dwarn_at(d, line, "material '%s' has *DAMPING, HOURGLASS=, which damps M3D4 elements only: %lld %s element(s) "
                        "of this section are not damped by it (docs/THEORY.md \"Hourglass damping\")",
               m->mats[s->material].name, (long long)not_q4, kernel_name(not_q4_type));
  }
  /* after a section error its elements would be reported again as having none */
  if (!d->nerr) CALL(unsectioned_report(d));
  for (int k = 0; k < d->nic; k++) {
    const set *es = &m->elsets[d->ics[k].elset];
    for (gidx i = 0; i < es->n; i++) {
      gidx e = es->idx[i];
      if (!is_membrane(m->etype[e])) {
        NOTE(derr(d, d->ics[k].line, "TYPE=STRESS applies to membranes only; element %lld is %s",
                  (long long)m->elem_id[e], kernel_name(m->etype[e])));
        break;
      }
      m->sigma0[e] = d->ics[k].sigma;
    }
  }
  return d->nerr || d->nquiet ? DECK_STOP : 0;
}

/* One entry per node and dof, the last given value winning (as Abaqus replaces a repeated
 * boundary condition), in the order of first mention. */
static void bc_dedup(deck *d, bc *list, gidx *n)
{
  if (*n == 0) return;
  gidx *pos = ps_malloc((size_t)d->m->nnode * 3 * sizeof *pos), k = 0;
  for (gidx i = 0; i < 3 * d->m->nnode; i++) pos[i] = -1;
  for (gidx i = 0; i < *n; i++) {
    gidx key = 3 * list[i].node + list[i].dof;
    if (pos[key] >= 0) list[pos[key]].value = list[i].value;
    else { pos[key] = k; list[k++] = list[i]; }
  }
  *n = k;
  free(pos);
}

static void cload_dedup(deck *d, cload *list, gidx *n)
{
  if (*n == 0) return;
  gidx *pos = ps_malloc((size_t)d->m->nnode * 3 * sizeof *pos), k = 0;
  for (gidx i = 0; i < 3 * d->m->nnode; i++) pos[i] = -1;
  for (gidx i = 0; i < *n; i++) {
    gidx key = 3 * list[i].node + list[i].dof;
    if (pos[key] >= 0) list[pos[key]] = list[i];
    else { pos[key] = k; list[k++] = list[i]; }
  }
  *n = k;
  free(pos);
}

/* ---- keyword lines ---- */
static int parse_keyword_line(deck *d, char *s, char *kwbuf, size_t kwlen)
{
  split_fields(d, s + 1); /* past the '*' */
  snprintf(kwbuf, kwlen, "%s", d->field[0]);
  normalize(kwbuf);
  d->nprm = 0;
  for (int f = 1; f < d->nfield; f++) {
    char *p = d->field[f], *eq = strchr(p, '=');
    if (!*p) return ERR("empty parameter between commas on the *%.40s line", kwbuf);
    if (d->nprm == MAX_PARAMS) return ERR("too many parameters on the *%.40s line (at most %d)", kwbuf, MAX_PARAMS);
    param *q = &d->prm[d->nprm];
    if (eq) { *eq = '\0'; q->value = trim(eq + 1); } else q->value = NULL;
    p = trim(p);
    if (strlen(p) >= sizeof q->name) return ERR("parameter name '%.40s...' is too long", p);
    snprintf(q->name, sizeof q->name, "%s", p);
    normalize(q->name);
    if (!q->name[0]) return ERR("parameter with no name ('=%.40s') on the *%.40s line", q->value, kwbuf);
    for (int i = 0; i < d->nprm; i++)
      if (strcmp(d->prm[i].name, q->name) == 0) return ERR("parameter %s is given twice", q->name);
    d->nprm++;
  }
  return 0;
}

static int check_params(deck *d)
{
  const keyword_def *k = &deck_keywords[d->kw];
  for (int i = 0; i < d->nprm; i++) {
    int ok = 0;
    for (int j = 0; j < KW_MAX_PARAMS && k->params[j]; j++) {
      size_t len = strlen(k->params[j]);
      int flag = k->params[j][len - 1] == '!';
      if (strncmp(k->params[j], d->prm[i].name, flag ? len - 1 : len) != 0 || d->prm[i].name[flag ? len - 1 : len]) continue;
      if (flag && d->prm[i].value) return ERR("parameter %s of *%s takes no value", d->prm[i].name, k->name);
      if (!flag && !d->prm[i].value && strcmp(d->prm[i].name, "NLGEOM") != 0)
        return ERR("parameter %s of *%s needs a value (%s=...)", d->prm[i].name, k->name, d->prm[i].name);
      if (!flag && d->prm[i].value && !d->prm[i].value[0])
        return ERR("parameter %s of *%s has an empty value", d->prm[i].name, k->name);
      ok = 1;
      break;
    }
    if (!ok) {
      char list[256] = "";
      for (int j = 0; j < KW_MAX_PARAMS && k->params[j]; j++) {
        size_t n = strlen(list);
        snprintf(list + n, sizeof list - n, "%s%.*s", j ? ", " : "", (int)strcspn(k->params[j], "!"), k->params[j]);
      }
      if (!list[0]) return ERR("*%s takes no parameters, got %.40s", k->name, d->prm[i].name);
      return ERR("unknown parameter %.40s for *%s (accepted: %s)", d->prm[i].name, k->name, list);
    }
  }
  return 0;
}

static int param_real(deck *d, const char *name, real *out, int *given)
{
  const char *v = param_get(d, name);
  *given = v != NULL;
  return v ? parse_real(d, v, name, out) : 0;
}

static int param_intv(deck *d, const char *name, int lo, int hi, int *out)
{
  const char *v = param_get(d, name);
  return v ? parse_int(d, v, name, lo, hi, out) : 0;
}

/* The choice c of *SOLVER (solver_choices) into its field of o (left as it is when not
 * given); an unknown choice is an error that lists the valid ones. */
static int param_choice(deck *d, const solver_choice *c, solver_opts *o)
{
  const char *v = param_get(d, c->param);
  if (!v) return 0;
  int e = solver_choice_value(c, v);
  if (!e) return ERR("%s=%.40s is unknown; use %s", c->param, v, c->deck_list);
  *solver_choice_field(o, c) = e;
  return 0;
}

/* FREQUENCY=n or TIME INTERVAL=x of *OUTPUT and *NODE PRINT (at most one; need: exactly one).
 * *freq and *interval keep their values when neither is given. */
static int param_every(deck *d, int need, int *freq, real *interval)
{
  const char *f = param_get(d, "FREQUENCY"), *t = param_get(d, "TIME INTERVAL");
  if (f && t) return ERR("*%s takes FREQUENCY= or TIME INTERVAL=, not both", kwname(d->kw));
  if (!f && !t) return need ? ERR("*%s needs FREQUENCY=n (every n increments) or TIME INTERVAL=x (every x of step time)", kwname(d->kw)) : 0;
  if (f) return parse_int(d, f, "FREQUENCY", 1, INT_MAX, freq);
  CALL(parse_real(d, t, "TIME INTERVAL", interval));
  if (!(*interval > 0)) return ERR("TIME INTERVAL=%s must be > 0", rtxt(*interval).s);
  *freq = 0;
  return 0;
}

/* The numeric value sv of *SOLVER (solver_values) into its field of o (left as it is when
 * not given), checked against its range. */
static int param_value(deck *d, const solver_value *sv, solver_opts *o)
{
  void *field = solver_value_field(o, sv);
  if (sv->integer) return param_intv(d, sv->param, (int)sv->lo, (int)sv->hi, (int *)field);
  int g;
  real v;
  CALL(param_real(d, sv->param, &v, &g));
  if (!g) return 0;
  if (!(v > sv->lo) || (sv->hi > 0 && !(v < sv->hi))) return ERR("%s %s %s", sv->param, rtxt(v).s, sv->range);
  *(real *)field = v;
  return 0;
}

static int kw_solver(deck *d, solver_opts *o)
{
  for (int k = 0; k < SOLVER_NVALUE; k++) CALL(param_value(d, &solver_values[k], o));
  for (int c = 0; c < SOLVER_NCHOICE; c++) CALL(param_choice(d, &solver_choices[c], o));
  return 0;
}

/* ---- keyword lines: one begin function per keyword (deck_keywords[].begin), run when the
 * keyword line's parameters have passed check_params ---- */
static int begin_node(deck *d)
{
  const char *v;
  int created;
  d->nset = -1;
  if ((v = param_get(d, "NSET"))) { CALL(check_name(d, v, "node set name")); d->nset = set_find_or_create(d, 0, v, &created); }
  return 0;
}

/* TYPE= is parasol's name, a mesher's alias (one warning per name and deck) or an error that
 * says what to write instead. */
static int element_type_of(deck *d, const char *v)
{
  if ((d->etype = kernel_type_from_name(v)) < 0) {
    for (int k = 0; k < NALIASES; k++)
      if (strcasecmp(v, deck_aliases[k].name) == 0) {
        d->etype = deck_aliases[k].type;
        if (!d->warned[k]++)
          dwarn(d, "TYPE=%s (%s) is read as %s, a membrane: no bending or drilling stiffness%s (docs/INPUT.md \"From gmsh\")",
                deck_aliases[k].name, deck_aliases[k].what, kernel_name(d->etype),
                deck_aliases[k].reduced ? ", and full integration, not the reduced one" : "");
        break;
      }
  }
  for (int k = 0; d->etype < 0 && k < NNOELEMENT; k++)
    if (strcasecmp(v, deck_no_element[k].name) == 0)
      return ERR("element TYPE=%s: %s", deck_no_element[k].name, deck_no_element[k].hint);
  if (d->etype < 0)
    return ERR("element TYPE=%.40s is unknown; use M3D3, M3D4, M3D6, M3D8, M3D9, T3D2 or MASS (or a "
               "mesher's CPS3, S3, S3R, STRI3, CPS4, CPS4R, S4, S4R, M3D4R, CPS6, STRI65, S6, CPS8, "
               "CPS8R, S8R, M3D8R, S9R5, read as membranes)", v);
  return 0;
}

static int begin_element(deck *d)
{
  const char *v = NULL;
  int created;
  CALL(param_need(d, "TYPE", &v));
  CALL(element_type_of(d, v));
  d->elset = -1; d->npend = 0;
  if ((v = param_get(d, "ELSET"))) { CALL(check_name(d, v, "element set name")); d->elset = set_find_or_create(d, 1, v, &created); }
  return 0;
}

/* *NSET / *ELSET: the members the set has already are marked, so that none is added twice
 * (end_set clears the marks). */
static int begin_set(deck *d)
{
  model *m = d->m;
  const char *v = NULL;
  int created;
  d->set_is_elem = d->kw == K_ELSET;
  CALL(param_need(d, d->set_is_elem ? "ELSET" : "NSET", &v));
  CALL(check_name(d, v, d->set_is_elem ? "element set name" : "node set name"));
  d->generate = param_get(d, "GENERATE") != NULL;
  d->set = set_find_or_create(d, d->set_is_elem, v, &created);
  mark_fit(d, (size_t)(d->set_is_elem ? m->nelem : m->nnode));
  const set *s = d->set_is_elem ? &m->elsets[d->set] : &m->nsets[d->set];
  for (gidx i = 0; i < s->n; i++) d->mark[s->idx[i]] = 1;
  return 0;
}

/* NAME= of *MATERIAL / *AMPLITUDE (what: "material", "amplitude"): a valid name that no earlier
 * one of them has (find). */
static int param_new_name(deck *d, const char *what, int (*find)(const model *, const char *), const char **out)
{
  char label[32];
  CALL(param_need(d, "NAME", out));
  snprintf(label, sizeof label, "%s name", what);
  CALL(check_name(d, *out, label));
  if (find(d->m, *out) >= 0) return ERR("%s '%.79s' is defined twice", what, *out);
  return 0;
}

static int begin_material(deck *d)
{
  const char *v = NULL;
  CALL(param_new_name(d, "material", model_find_material, &v));
  d->mat = PUSH_NAMED(d->m->mats, d->m->nmat, v);
  return 0;
}

/* The material options (KW_MATERIAL_OPTION) follow a *MATERIAL line or one another. */
static int begin_material_option(deck *d)
{
  if (d->mat < 0) return ERR("*%s is a material option: put it right after a *MATERIAL line (or another of its options)", kwname(d->kw));
  return 0;
}

static int begin_elastic(deck *d)
{
  const char *v;
  CALL(begin_material_option(d));
  if (cur_mat(d)->has_elastic) return ERR("material '%s' has *ELASTIC twice", cur_mat(d)->name);
  if ((v = param_get(d, "TYPE")) && strcasecmp(v, "ISOTROPIC") != 0 && strcasecmp(v, "ISO") != 0)
    return ERR("*ELASTIC, TYPE=%.40s is not supported: parasol's materials are isotropic (TYPE=ISOTROPIC, the default)", v);
  return 0;
}

static int begin_damping(deck *d)
{
  CALL(begin_material_option(d));
  const char *va = param_get(d, "ALPHA"), *vb = param_get(d, "BETA"), *vh = param_get(d, "HOURGLASS");
  if (!va && !vb && !vh)
    return ERR("*DAMPING needs ALPHA= (mass-proportional, 1/s), BETA= (stiffness-proportional, s) or HOURGLASS= "
               "(M3D4 hourglass velocity, 1/s), or several");
  real a = 0, b = 0, h = 0;
  if (va) CALL(parse_real(d, va, "damping ALPHA", &a));
  if (a < 0) return ERR("damping ALPHA=%s must be >= 0", rtxt(a).s);
  if (vb) CALL(parse_real(d, vb, "damping BETA", &b));
  if (b < 0) return ERR("damping BETA=%s must be >= 0", rtxt(b).s);
  if (vh) CALL(parse_real(d, vh, "damping HOURGLASS", &h));
  if (h < 0) return ERR("damping HOURGLASS=%s must be >= 0", rtxt(h).s);
  cur_mat(d)->damping = a;
  cur_mat(d)->damping_beta = b;
  cur_mat(d)->damping_hourglass = h;
  return 0;
}

static int begin_nocomp(deck *d)
{
  CALL(begin_material_option(d));
  cur_mat(d)->no_compression = 1;
  return 0;
}

/* *MEMBRANE SECTION, *SOLID SECTION, *MASS: the names are kept; model_finish finds the set
 * and the material (a deck may define them after the section). */
static int begin_section(deck *d)
{
  model *m = d->m;
  const char *es = NULL, *mat = "";
  CALL(param_need(d, "ELSET", &es));
  CALL(check_name(d, es, "element set name"));
  if (d->kw != K_MASS) { CALL(param_need(d, "MATERIAL", &mat)); CALL(check_name(d, mat, "material name")); }
  PUSH(m->secs, m->nsec);
  PUSH(d->secnames, m->nsec);
  m->secs[m->nsec] = (section){d->kw == K_MEMSEC ? SEC_MEMBRANE : d->kw == K_SOLSEC ? SEC_SOLID : SEC_MASS, -1, -1, 0, d->line};
  snprintf(d->secnames[m->nsec].elset, MODEL_NAME_LEN, "%s", es);
  snprintf(d->secnames[m->nsec].mat, MODEL_NAME_LEN, "%s", mat);
  m->nsec++;
  return 0;
}

static int begin_ic(deck *d)
{
  const char *v = NULL;
  CALL(param_need(d, "TYPE", &v));
  if (strcasecmp(v, "VELOCITY") == 0) d->ic_stress = 0;
  else if (strcasecmp(v, "STRESS") == 0) d->ic_stress = 1;
  else return ERR("*INITIAL CONDITIONS TYPE=%.40s is unknown; use VELOCITY or STRESS", v);
  return 0;
}

static int begin_amplitude(deck *d)
{
  d->amp_have_t = 0;   /* no time waits for its value */
  const char *v = NULL;
  CALL(param_new_name(d, "amplitude", model_find_amplitude, &v));
  d->amp = PUSH_NAMED(d->m->amps, d->m->namp, v);
  return 0;
}

/* *STEP closes the model data (the first one) and opens a step before its parameters are
 * judged, so that its lines read on after an error in them. */
static int begin_step(deck *d)
{
  model *m = d->m;
  const char *v;
  if (!d->model_done) CALL(model_finish(d));
  PUSH(m->steps, m->nstep);
  memset(&m->steps[m->nstep], 0, sizeof m->steps[0]);
  m->steps[m->nstep].kind = -1;
  m->steps[m->nstep].line = d->line;
  m->steps[m->nstep].solver = (solver_opts){-1, -1, -1, -1, -1, PRECOND_DEFAULT, FORCING_DEFAULT,
                                            PREDICT_DEFAULT, PRODUCT_DEFAULT, GLOB_DEFAULT, TANGENT_DEFAULT,
                                            MASS_DEFAULT, KRYLOV_DEFAULT};
  m->nstep++;
  d->in_step = 1; d->step_line = d->line;
  d->file_freq &= 1;
  if ((v = param_get(d, "NLGEOM")) && v[0] && strcasecmp(v, "YES") != 0)
    return ERR("NLGEOM=%.40s: parasol is always geometrically nonlinear; write NLGEOM or NLGEOM=YES", v);
  if ((v = param_get(d, "INC"))) CALL(parse_int(d, v, "INC", 1, INT_MAX, &cur_step(d)->max_inc));
  return 0;
}

static int begin_endstep(deck *d)
{
  step *st = cur_step(d);
  if (st->kind < 0) return derr(d, d->line, "the step opened at %s has no *DYNAMIC or *STATIC", at_line(d, st->line, d->line).s);
  bc_dedup(d, st->bcs, &st->nbc);
  cload_dedup(d, st->cloads, &st->ncload);
  d->in_step = 0;
  return 0;
}

/* The parameters of *DYNAMIC that steer automatic increments: refused with DIRECT. */
static int dynamic_auto_params(deck *d, step *st)
{
  const char *v;
  if ((v = param_get(d, "ERROR TOL"))) {
    if (st->direct)
      return ERR("ERROR TOL sets the accuracy of automatic increments; DIRECT fixes them: give one or the other");
    CALL(parse_real(d, v, "ERROR TOL", &st->err_tol));
    if (!(st->err_tol > 0 && st->err_tol <= 1))
      return ERR("ERROR TOL=%s must lie in (0, 1] (the local error per increment, relative)", rtxt(st->err_tol).s);
  }
  if ((v = param_get(d, "NEWTON TARGET"))) {
    if (st->direct)
      return ERR("NEWTON TARGET steers automatic increments; DIRECT fixes them: give one or the other");
    CALL(parse_int(d, v, "NEWTON TARGET", 1, 1000, &st->newton_target));
  }
  return 0;
}

/* *DYNAMIC / *STATIC: the step's procedure, one per step. */
static int begin_procedure(deck *d)
{
  const char *v;
  step *st = cur_step(d);
  if (st->kind >= 0) return ERR("the step opened at %s already has a *%s; one procedure per step",
                                at_line(d, st->line, d->line).s, st->kind == STEP_DYNAMIC ? "DYNAMIC" : "STATIC");
  st->kind = d->kw == K_DYNAMIC ? STEP_DYNAMIC : STEP_STATIC;
  st->alpha = 0;
  st->direct = param_get(d, "DIRECT") != NULL;
  if (d->kw != K_DYNAMIC) return 0;
  if ((v = param_get(d, "ALPHA"))) {
    CALL(parse_real(d, v, "ALPHA", &st->alpha));
    if (st->alpha < -1.0 / 3.0 - 1e-12 || st->alpha > 0)
      return ERR("HHT ALPHA=%s must lie in [-1/3, 0]", rtxt(st->alpha).s);
  }
  return dynamic_auto_params(d, st);
}

/* *DLOAD / *CLOAD, AMPLITUDE=: the amplitude their data lines follow (-1: constant). */
static int begin_load(deck *d)
{
  const char *v;
  d->load_amp = -1;
  if ((v = param_get(d, "AMPLITUDE")) && (d->load_amp = model_find_amplitude(d->m, v)) < 0)
    return ERR("AMPLITUDE=%.79s is not defined: no *AMPLITUDE before this line has that name", v);
  return 0;
}

static int begin_solver(deck *d)
{
  return kw_solver(d, d->in_step ? &cur_step(d)->solver : &d->m->solver);
}

static int begin_output(deck *d)
{
  model *m = d->m;
  int f = 0;
  real iv = 0;
  CALL(param_every(d, 1, &f, &iv));
  if (d->in_step) { cur_step(d)->output_freq = f; cur_step(d)->output_interval = iv; }
  else { m->output_freq = f; m->output_interval = iv; }
  d->file_freq &= d->in_step ? 1 : 2;   /* a *NODE FILE after it starts anew */
  return 0;
}

/* *NODE FILE / *EL FILE, CalculiX's frame requests: FREQUENCY=n (default 1) as *OUTPUT's; the
 * smallest of a scope's *NODE FILE and *EL FILE wins, as ccx writes both into one file. */
static int begin_filefreq(deck *d)
{
  model *m = d->m;
  const char *v;
  int f = 1;
  if ((v = param_get(d, "FREQUENCY"))) CALL(parse_int(d, v, "FREQUENCY", 1, INT_MAX, &f));
  if ((v = param_get(d, "OUTPUT")) && strcasecmp(v, "2D") != 0 && strcasecmp(v, "3D") != 0)
    return ERR("OUTPUT=%.40s is unknown; use 2D or 3D (parasol's frames are the membrane surface either way)", v);
  int *freq = d->in_step ? &cur_step(d)->output_freq : &m->output_freq;
  real *iv = d->in_step ? &cur_step(d)->output_interval : &m->output_interval;
  int both = d->in_step ? 2 : 1;   /* bit for the scope: model 1, step 2 */
  if ((d->file_freq & both) && *freq > 0 && *freq < f) f = *freq;
  *freq = f; *iv = 0;
  d->file_freq |= both;
  return 0;
}

static int begin_nodeprint(deck *d)
{
  model *m = d->m;
  const char *v = NULL;
  node_print p = {-1, 1, 0, 0, 1, d->kw_line};
  CALL(param_need(d, "NSET", &v));
  if ((p.nset = model_find_nset(m, v)) < 0)
    return ERR("NSET=%.79s is not defined: no *NSET or *NODE, NSET= defines it", v);
  CALL(param_every(d, 0, &p.freq, &p.interval));
  if (p.interval > 0) p.freq = 0;
  node_print **list = d->in_step ? &cur_step(d)->prints : &m->prints;
  int *n = d->in_step ? &cur_step(d)->nprint : &m->nprint;
  PUSH(*list, *n);
  (*list)[(*n)++] = p;
  return 0;
}

/* The begin of keyword line d->kw: a keyword that is no material option ends the current
 * material (KW_MATERIAL_OPTION). */
static int kw_begin(deck *d)
{
  const keyword_def *k = &deck_keywords[d->kw];
  if (!(k->flags & KW_MATERIAL_OPTION)) d->mat = -1;
  return k->begin ? k->begin(d) : 0;
}

/* Read a whole file into *out (NUL not appended) for deck_read and *INCLUDE: it stops at the
 * first byte no deck has (a NUL, a control character), so the parser reports it with its line
 * and /dev/zero or a binary file is not read to the end. 0, or -1 with *why filled. */
static int deck_load(const char *path, char **out, size_t *outlen, char *why, size_t whylen)
{
  FILE *f = fopen(path, "rb");
  if (!f) { snprintf(why, whylen, "cannot open the deck: %s", strerror(errno)); return -1; }
  size_t cap = 1 << 16, len = 0;
  char *buf = ps_malloc(cap);
  for (;;) {
    if (len == cap) {
      if (cap > DECK_MAX_BYTES) {
        free(buf); fclose(f);
        snprintf(why, whylen, "the deck is larger than %zu bytes", DECK_MAX_BYTES);
        return -1;
      }
      cap *= 2;
      buf = ps_realloc(buf, cap);
    }
    size_t got = fread(buf + len, 1, cap - len, f);
    size_t bad_at = 0;
    for (size_t i = len; i < len + got && !bad_at; i++) {
      unsigned char c = (unsigned char)buf[i];
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) bad_at = i + 1;
    }
    len += got;
    if (bad_at) { len = bad_at; break; }
    if (got == 0) break;
  }
  int bad = ferror(f);
  int e = errno;
  fclose(f);
  if (bad) { free(buf); snprintf(why, whylen, "cannot read the deck: %s", strerror(e)); return -1; }
  *out = buf;
  *outlen = len;
  return 0;
}

/* *INCLUDE, INPUT=FILE: FILE (relative to the directory of the file that names it) becomes
 * the source read next; its lines continue the current keyword block. */
static int begin_include(deck *d)
{
  const char *v = NULL;
  CALL(param_need(d, "INPUT", &v));
  char name[4096];
  size_t vl = strlen(v);
  if (vl >= 2 && v[0] == '"' && v[vl - 1] == '"') { v++; vl -= 2; }   /* INPUT="a file.inp" */
  if (vl == 0) return ERR("*INCLUDE, INPUT= names no file");
  const char *parent = d->files[d->src[d->depth].file], *slash = strrchr(parent, '/');
  int dirlen = v[0] == '/' || !slash ? 0 : (int)(slash - parent + 1);
  if ((size_t)dirlen + vl >= sizeof name)
    return ERR("*INCLUDE, INPUT=%.40s...: the path is longer than %zu characters", v, sizeof name - 1);
  snprintf(name, sizeof name, "%.*s%.*s", dirlen, parent, (int)vl, v);
  if (d->depth == DECK_MAX_INCLUDE)
    return ERR("*INCLUDE of %.200s is nested more than %d files deep (does a file include itself?)", name, DECK_MAX_INCLUDE);
  char why[512], *buf;
  size_t len;
  struct stat sb;
  /* a FIFO or a terminal would wait for input that never comes (the deck itself is named on
   * the command line; an include may be anything a deck says) */
  if (stat(name, &sb) == 0 && !S_ISREG(sb.st_mode))
    return ERR("*INCLUDE, INPUT=%.*s: %s is not a regular file", (int)vl, v, name);
  if (deck_load(name, &buf, &len, why, sizeof why))
    return ERR("*INCLUDE, INPUT=%.*s: %s: %s", (int)vl, v, name, why);
  PUSH(d->files, d->nfile);
  d->files[d->nfile] = ps_malloc(strlen(name) + 1);
  strcpy(d->files[d->nfile], name);
  deck_src *sr = &d->src[++d->depth];
  *sr = (deck_src){buf, buf, len, 0, 0, d->nfile++};
  deck_seg_push(d, sr->file, 0);
  return 0;
}

static int keyword_line(deck *d, char *s)
{
  char name[128];
  int prc = parse_keyword_line(d, s, name, sizeof name);
  int kw = -1;
  for (int k = 1; k < NKEYWORDS; k++)
    if (strcmp(name, deck_keywords[k].name) == 0) { kw = k; break; }
  if (kw >= 0 && (deck_keywords[kw].flags & KW_IN_BLOCK) && !prc) {
    /* not the end of the block: an included file may hold the block's data lines */
    int saved = d->kw;
    d->kw = kw;
    int rc = check_params(d);
    if (!rc) rc = deck_keywords[kw].begin(d);
    d->kw = saved;
    if (rc) { deck_note(d, rc); return DECK_STOP; }   /* the rest would miss what the file holds */
    return 0;
  }
  if (d->kw != K_SKIP) NOTE(block_end(d));
  d->kw = K_SKIP;          /* until this keyword line is accepted */
  d->elem_skip = 0;
  if (prc) return prc;
  if (kw < 0) {
    if (!name[0]) return ERR("a '*' with no keyword name");
    return ERR("unknown keyword *%.40s (see docs/INPUT.md for the keywords parasol reads)", name);
  }
  int where = deck_keywords[kw].where;
  if (kw == K_STEP && d->in_step)
    return ERR("*STEP inside the step opened at %s: close that one with *END STEP first", at_line(d, d->step_line, d->line).s);
  if (kw == K_ENDSTEP && !d->in_step) return ERR("*END STEP without a *STEP");
  if (where == W_STEP && !d->in_step) return ERR("*%s belongs inside a step: put it between *STEP and *END STEP", name);
  if (where == W_MODEL && kw != K_STEP && d->in_step)
    return ERR("*%s is model data: it cannot appear inside a step (opened at %s)", name, at_line(d, d->step_line, d->line).s);
  if (where == W_MODEL && kw != K_STEP && d->model_done)
    return ERR("*%s is model data: put it before the first *STEP", name);
  d->kw = kw; d->kw_line = d->line; d->ndata = 0;
  d->block_nerr = d->nerr + d->nquiet;
  d->nkeywords++;
  int rc = check_params(d);
  if (!rc) rc = kw_begin(d);
  if (rc && kw == K_NODE) d->lost_nodes = 1;
  if (rc && kw == K_ELEMENT) d->lost_elems = 1;
  /* a *STEP whose parameter failed is open all the same: its lines belong to it */
  if (rc && kw != K_STEP) d->kw = K_SKIP;
  return rc;
}

/* One history file per node set (OUT/history-NAME.csv): a set printed twice in one step
 * (model-level and step-level requests together) would write one file twice, and a set
 * printed in several steps keeps the columns of its first request. The later line is the
 * one refused. */
static int prints_check(deck *d)
{
  const model *m = d->m;
  for (int s = 0; s < m->nstep; s++) {
    const int np = m->nprint + m->steps[s].nprint;
    for (int i = 0; i < np; i++)
      for (int j = i + 1; j < np; j++) {
        const node_print *a = i < m->nprint ? &m->prints[i] : &m->steps[s].prints[i - m->nprint];
        const node_print *b = j < m->nprint ? &m->prints[j] : &m->steps[s].prints[j - m->nprint];
        if (a->nset != b->nset) continue;
        if (a->line > b->line) { const node_print *t = a; a = b; b = t; }
        return derr(d, b->line, "*NODE PRINT, NSET=%s: line %d prints this set in step %d already; one *NODE PRINT "
                    "per set and step, as both would write history-%s.csv (name U and RF on one data line, or "
                    "print another *NSET)", m->nsets[b->nset].name, a->line, s + 1, m->nsets[b->nset].name);
      }
  }
  /* the first request of each set (lowest line) fixes its file's columns */
  for (int s = 0; s < m->nstep; s++)
    for (int i = 0; i < m->steps[s].nprint; i++) {
      const node_print *b = &m->steps[s].prints[i], *a = NULL;
      for (int t = -1; t < m->nstep; t++) {
        const int n = t < 0 ? m->nprint : m->steps[t].nprint;
        const node_print *p = t < 0 ? m->prints : m->steps[t].prints;
        for (int k = 0; k < n; k++)
          if (p[k].nset == b->nset && p[k].line < b->line && (!a || p[k].line < a->line)) a = &p[k];
      }
      if (a && (a->u != b->u || a->rf != b->rf))
        return derr(d, b->line, "*NODE PRINT, NSET=%s asks for %s, but line %d asked for %s: history-%s.csv keeps the "
                    "columns of its first request in every step", m->nsets[b->nset].name,
                    b->u && b->rf ? "U and RF" : b->u ? "U" : "RF", a->line,
                    a->u && a->rf ? "U and RF" : a->u ? "U" : "RF", m->nsets[b->nset].name);
    }
  return 0;
}

/* ---- the line loop ---- */
/* The next line of the deck and its *INCLUDE files into d->buf (counted in d->line): 1, 0 at
 * the end of the deck, or DECK_STOP after an error that ends the reading (noted). */
static int deck_next_line(deck *d)
{
  deck_src *sr = &d->src[d->depth];
  while (sr->pos >= sr->len) {
    if (d->depth == 0) return 0;
    free(sr->owned);
    sr->owned = NULL;
    d->depth--;
    deck_seg_push(d, d->src[d->depth].file, d->src[d->depth].line);   /* back in the parent */
    sr = &d->src[d->depth];
  }
  if (sr->len > DECK_MAX_BYTES) { deck_note(d, derr(d, 0, "the deck is larger than %zu bytes", DECK_MAX_BYTES)); return DECK_STOP; }
  const char *buf = sr->buf;
  size_t pos = sr->pos, end = pos;
  if (pos == 0 && sr->len >= 3 && (unsigned char)buf[0] == 0xEF && (unsigned char)buf[1] == 0xBB && (unsigned char)buf[2] == 0xBF)
    pos = end = 3;
  while (end < sr->len && buf[end] != '\n') end++;
  if (d->line == INT_MAX) { deck_note(d, derr(d, 0, "the deck and its *INCLUDE files have more than %d lines", INT_MAX)); return DECK_STOP; }
  d->line++;
  sr->line++;
  size_t n = end - pos;
  sr->pos = end + 1;
  if (n && buf[pos + n - 1] == '\r') n--;
  if (n > DECK_MAX_LINE) { deck_note(d, ERR("line is %zu characters long; the limit is %d", n, DECK_MAX_LINE)); return DECK_STOP; }
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)buf[pos + i];
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      deck_note(d, ERR("byte 0x%02x at column %zu: a deck is plain text (is this a binary file?)", c, i + 1));
      return DECK_STOP;
    }
  }
  memcpy(d->buf, buf + pos, n);
  d->buf[n] = '\0';
  return 1;
}

static int deck_parse(deck *d)
{
  model *m = d->m;
  d->buf = ps_malloc(DECK_MAX_LINE + 2);
  d->field = ps_malloc((DECK_MAX_LINE + 2) * sizeof *d->field); /* commas + 1 */
  for (;;) {
    int got = deck_next_line(d);
    if (got == DECK_STOP) return DECK_STOP;
    if (!got) break;
    char *s = d->buf;
    while (is_blank(*s)) s++;
    if (!*s) continue;
    if (s[0] == '*' && s[1] == '*') continue;
    if (s[0] == '*') { NOTE(keyword_line(d, s)); continue; }
    if (d->kw == K_SKIP) continue;
    if (d->kw == K_NONE) { d->kw = K_SKIP; NOTE(ERR("data line before any keyword (a keyword line starts with '*')")); continue; }
    if (d->kw == K_ELEMENT && d->elem_skip) {  /* the rest of an element line that failed */
      split_fields(d, s);
      d->elem_skip = d->trailing_comma;
      continue;
    }
    d->ndata++;
    const keyword_def *k = &deck_keywords[d->kw];
    if (k->data == DATA_TEXT) { d->field[0] = trim(s); d->nfield = 1; NOTE(data_line(d)); continue; }
    if (k->data == DATA_NONE) {
      d->kw = K_SKIP;
      NOTE(ERR("*%s takes no data lines", k->name));
      continue;
    }
    if (k->data == DATA_ONE && d->ndata > 1) {
      d->kw = K_SKIP;
      NOTE(ERR("*%s takes exactly one data line; this is a second one", k->name));
      continue;
    }
    split_fields(d, s);
    int rc = data_line(d);
    if (rc && d->kw == K_ELEMENT) { d->npend = 0; d->elem_skip = d->trailing_comma; d->lost_elems = 1; }
    if (rc && d->kw == K_NODE) d->lost_nodes = 1;
    NOTE(rc);
  }
  if (d->nkeywords == 0 && d->nerr == 0) NOTE(derr(d, 0, "the deck is empty: no keyword lines"));
  if (d->kw != K_SKIP) NOTE(block_end(d));
  if (d->in_step) NOTE(derr(d, d->step_line, "the step opened here is not closed: add *END STEP"));
  if (!d->model_done) CALL(model_finish(d));
  if (m->nstep == 0 && d->nerr == 0) NOTE(derr(d, 0, "the deck has no step: add *STEP, a *DYNAMIC or *STATIC line, and *END STEP"));
  if (d->nerr || d->nquiet) return DECK_STOP;
  NOTE(prints_check(d));
  if (d->nerr) return DECK_STOP;
  bc_dedup(d, m->bcs, &m->nbc);
  bc_dedup(d, m->init_vel, &m->niv);
  model_build_maps(m);
  return 0;
}

int deck_read_buffer(const char *name, const char *buf, size_t len, model *m)
{
  model_init(m);
  deck d;
  memset(&d, 0, sizeof d);
  d.path = name;
  d.m = m;
  d.mat = -1;
  d.nset = d.elset = -1;
  d.files = ps_malloc(16 * sizeof *d.files);
  d.files[d.nfile++] = (char *)name;
  deck_seg_push(&d, 0, 0);
  d.src[0] = (deck_src){buf, NULL, len, 0, 0, 0};
  snprintf(m->path, sizeof m->path, "%s", name);
  m->eptr = grow(NULL, 0, sizeof *m->eptr);
  m->eptr[0] = 0;
  int rc = deck_parse(&d);
  if (rc) {
    if (d.nerr >= DECK_MAX_ERRORS)
      rc = ps_error(PS_EINPUT, "%s\n%s: stopped after %d errors", d.errs, name, DECK_MAX_ERRORS);
    else
      rc = ps_error(PS_EINPUT, "%s", d.nerr ? d.errs : "deck reader stopped with no message");
  }
  for (int k = 1; k <= d.depth; k++) free(d.src[k].owned);
  for (int k = 1; k < d.nfile; k++) free(d.files[k]);
  free(d.files); free(d.segs); free(d.errs);
  free(d.buf); free(d.field);
  idmap_free(&d.nodes); idmap_free(&d.elems); idmap_free(&d.elem_sets);
  free(d.node_line); free(d.elem_line); free(d.mark); free(d.secnames); free(d.ics);
  if (rc) model_destroy(m);
  return rc;
}

int deck_read(const char *path, model *m)
{
  model_init(m);
  char why[512], *buf;
  size_t len;
  if (deck_load(path, &buf, &len, why, sizeof why)) return ps_error(PS_EINPUT, "%s: %s", path, why);
  int rc = deck_read_buffer(path, buf, len, m);
  free(buf);
  return rc;
}

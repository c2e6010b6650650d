/* t502_deck_scale: a 10^5-element deck (with a *DLOAD line per element) reads in at most 30
 * times the CPU time of a 10^4-element one built the same way (linear reading gives ~10, an
 * O(n^2) lookup ~100; a ratio, so the machine's speed cancels),
 * and the reader's smaller promises hold on decks built in memory: CRLF and a UTF-8 BOM,
 * lower case, trailing commas, a repeated boundary condition (the last value wins),
 * GENERATE over a huge id range, sets that grow over several blocks, the buffer's name in
 * messages, and a clean refusal of an element line continued into a keyword. */
#include "deck.h"
#include "error.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int fails;
#define EXPECT(cond) do { if (!(cond)) { fprintf(stderr, "t502:%d: expected %s\n", __LINE__, #cond); fails++; } } while (0)

typedef struct { char *p; size_t n, cap; } sbuf;
static void put(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#include <stdarg.h>
static void put(sbuf *b, const char *fmt, ...)
{
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(b->p + b->n, b->cap - b->n, fmt, ap);
    va_end(ap);
    if (k >= 0 && (size_t)k < b->cap - b->n) { b->n += (size_t)k; return; }
    b->cap = b->cap ? 2 * b->cap : 1 << 20;
    b->p = realloc(b->p, b->cap);
  }
}

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); /* CPU time: the shared machine may be loaded */
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* reads an nx x ny M3D4 deck, checks what it holds; its CPU time, or -1 on a failure */
static double big_deck(int nx, int ny)
{
  sbuf b = {0};
  put(&b, "*HEADING\nscale test\n*NODE, NSET=ALL\n");
  /* node ids scattered (x 7 + 1000) so that the id map is really exercised */
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++)
      put(&b, "%d, %.6f, %.6f, 0\n", 7 * (j * (nx + 1) + i) + 1000, i * 0.01, j * 0.01);
  put(&b, "*ELEMENT, TYPE=M3D4, ELSET=SKIN\n");
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      int n0 = j * (nx + 1) + i;
      put(&b, "%d, %d, %d, %d, %d\n", j * nx + i + 1, 7 * n0 + 1000, 7 * (n0 + 1) + 1000,
          7 * (n0 + nx + 2) + 1000, 7 * (n0 + nx + 1) + 1000);
    }
  put(&b, "*NSET, NSET=EDGE, GENERATE\n1000, %d, 7\n", 7 * nx + 1000);
  put(&b, "*MATERIAL, NAME=M\n*ELASTIC\n1e6, 0.3\n*DENSITY\n1\n"
          "*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=M\n1e-3\n*BOUNDARY\nEDGE, 1, 3\n"
          "*STEP\n*DYNAMIC\n1e-4, 1e-2\n*DLOAD\nSKIN, P, 1\n");
  /* element-by-element pressure, as some generators write it: must stay linear */
  for (int e = 1; e <= nx * ny; e++) put(&b, "%d, P, 0.5\n", e);
  put(&b, "*END STEP\n");
  model m;
  double t0 = now();
  int rc = deck_read_buffer("big.inp", b.p, b.n, &m);
  double dt = now() - t0;
  if (rc) { fprintf(stderr, "t502: %s\n", ps_errmsg()); fails++; free(b.p); return -1; }
  EXPECT(m.nnode == (gidx)(nx + 1) * (ny + 1));
  EXPECT(m.nelem == (gidx)nx * ny);
  EXPECT(m.nsets[1].n == nx + 1);
  EXPECT(m.nbc == 3 * (nx + 1));
  EXPECT(model_elem_index(&m, 1234) == 1233);
  EXPECT(model_node_index(&m, 7 * 5000 + 1000) == 5000);
  EXPECT(m.steps[0].ndload == 1 + nx * ny && m.nelset == 1 + nx * ny);
  EXPECT(m.elsets[m.steps[0].dloads[77].elset].idx[0] == 76);
  model_destroy(&m);
  free(b.p);
  return dt;
}

static const char small[] =
  "\xEF\xBB\xBF** BOM, CRLF, lower case, trailing commas\r\n"
  "*node, nset=a\r\n"
  "1, 0, 0, 0,\r\n"
  "2, 1, 0, 0\r\n"
  "   ** an indented comment\r\n"
  "3, 0, 1, 0\r\n"
  "*node, nset=A\r\n"
  "1000000000000000000, 1, 1, 0\r\n"
  "*element, type=m3d3, elset=s\r\n"
  "5, 1, 2, 3\r\n"
  "*nset, nset=big, generate\r\n"
  "1, 9000000000000000000, 1\r\n"
  "*nset, nset=Big\r\n"
  "big, 2\r\n"
  "*material, name=m\r\n"
  "*elastic\r\n"
  "1e6, 0.3,\r\n"
  "*membrane section, elset=s, material=m\r\n"
  "1e-3\r\n"
  "*initial conditions, type=stress\r\n"
  "5, 2.5\r\n"
  "*boundary\r\n"
  "1, 1, 3\r\n"
  "1, 2, 2, 0.5\r\n"
  "*step\r\n"
  "*static\r\n"
  "0.5, 1\r\n"
  "*end step\r\n";

static void small_deck(void)
{
  model m;
  int rc = deck_read_buffer("mem.inp", small, sizeof small - 1, &m);
  if (rc) { fprintf(stderr, "t502: %s\n", ps_errmsg()); fails++; return; }
  EXPECT(m.nnode == 4 && m.nelem == 1);
  EXPECT(m.nnset == 2);
  EXPECT(strcmp(m.nsets[0].name, "a") == 0 && m.nsets[0].n == 4);     /* two *NODE blocks, one set */
  EXPECT(m.nsets[1].n == 4 && m.nsets[1].idx[3] == 3);                 /* huge GENERATE, ascending ids */
  EXPECT(m.sigma0[0] == 2.5);
  EXPECT(m.nbc == 3 && m.bcs[1].dof == 1 && m.bcs[1].value == 0.5);    /* the last value wins, first position kept */
  EXPECT(m.steps[0].kind == STEP_STATIC && m.steps[0].dt == 0.5);
  model_destroy(&m);

  /* a message names the buffer and the line */
  static const char bad[] = "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=M3D9\n1, 1,\n*STEP\n";
  rc = deck_read_buffer("mem.inp", bad, sizeof bad - 1, &m);
  EXPECT(rc == PS_EINPUT);
  EXPECT(strncmp(ps_errmsg(), "mem.inp:4: element 1 of TYPE=M3D9 needs 9 nodes, got 1", 54) == 0);
  EXPECT(m.nnode == 0 && m.node_id == NULL);

  /* no file */
  rc = deck_read("tests/decks/does-not-exist.inp", &m);
  EXPECT(rc == PS_EINPUT);
  EXPECT(strstr(ps_errmsg(), "does-not-exist.inp: cannot open the deck") != NULL);
  /* a directory is not a deck */
  rc = deck_read("tests/decks", &m);
  EXPECT(rc == PS_EINPUT);
}

int main(void)
{
  /* the smaller deck first and twice (the allocator and caches warm), the ratio on its faster read */
  double small = big_deck(40, 250);
  const double s2 = big_deck(40, 250);
  if (s2 >= 0 && s2 < small) small = s2;
  const double big = big_deck(400, 250);   /* 100000 M3D4 */
  if (small > 0 && big > 30 * small) {
    fprintf(stderr, "t502: the 10^5-element deck took %.3f s of CPU time, %.1f times the 10^4-element one's %.3f s (at most 30)\n",
            big, big / small, small);
    fails++;
  }
  small_deck();
  return fails ? 1 : 0;
}

/* env.c: the PARASOL_* environment switches, read once into one struct (see env.h). */
#include "env.h"
#include "error.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

static ps_env the_env;
static int env_done;

/* Every switch kept as text: its variable and its field. */
static const struct { const char *name; size_t off; } env_text[] = {
#define T(name, field) {name, offsetof(ps_env, field)}
  T("PARASOL_AMG_COARSEN", amg_coarsen), T("PARASOL_AMG_KIND", amg_kind),
  T("PARASOL_AMG_REBUILD", amg_rebuild), T("PARASOL_AMG_NODAL", amg_nodal),
  T("PARASOL_AMG_STRONG", amg_strong), T("PARASOL_AMG_GROW", amg_grow),
  T("PARASOL_AMG_SLACK", amg_slack), T("PARASOL_AMG_RELAX", amg_relax),
  T("PARASOL_AMG_RELAX_DOWN", amg_relax_down), T("PARASOL_AMG_RELAX_UP", amg_relax_up),
  T("PARASOL_AMG_SWEEPS", amg_sweeps), T("PARASOL_AMG_CHEBY", amg_cheby),
  T("PARASOL_AMG_SMOOTH", amg_smooth), T("PARASOL_AMG_SMOOTH_LEVELS", amg_smooth_levels),
  T("PARASOL_AMG_CYCLE", amg_cycle), T("PARASOL_AMG_CTYPE", amg_ctype),
  T("PARASOL_AMG_INTERP", amg_interp), T("PARASOL_AMG_ILU_TYPE", amg_ilu_type),
  T("PARASOL_AMG_ILU_LEVEL", amg_ilu_level), T("PARASOL_AMG_AGG", amg_agg),
  T("PARASOL_AMG_PMAX", amg_pmax), T("PARASOL_AMG_CAP", amg_cap),
  T("PARASOL_AMG_PROBE", amg_probe), T("PARASOL_AMG_PRINT", amg_print),
  T("PARASOL_AMG_DUMP", amg_dump),
  T("PARASOL_COARSE_NODES", coarse_nodes), T("PARASOL_COARSE_MODES", coarse_modes),
  T("PARASOL_COARSE_CYCLE", coarse_cycle), T("PARASOL_COARSE_REBUILD", coarse_rebuild),
  T("PARASOL_VTK_ZLIB", vtk_zlib), T("PARASOL_VTK_ASCII", vtk_ascii),
  T("PARASOL_EXCHANGE", exchange), T("PARASOL_SUM_DIRECT", sum_direct),
  T("PARASOL_SMPI_WARM", smpi_warm),
#undef T
};

/* A whole decimal integer >= 0 in [s, end). */
static int parse_count(const char *s, const char *end, long long *v)
{
  if (s == end) return 0;
  char *e;
  long long x = strtoll(s, &e, 10);
  if (e != end || x < 0 || *s == '-' || *s == '+' || *s == ' ') return 0;
  *v = x;
  return 1;
}

/* PARASOL_TEST_HOOKS: comma-separated kill-after=N, inject-inverted=R:I and cg-breakdown
 * (empty: none). */
static int read_hooks(ps_env *v, const char *s)
{
  if (!s || !*s) return 0;
  for (;;) {
    const char *end = s + strcspn(s, ","), *eq = memchr(s, '=', (size_t)(end - s));
    const size_t klen = eq ? (size_t)(eq - s) : (size_t)(end - s);
    long long a, b;
    if (eq && klen == 10 && !strncmp(s, "kill-after", klen) && parse_count(eq + 1, end, &a)) {
      v->kill_after = a;
    } else if (!eq && klen == 12 && !strncmp(s, "cg-breakdown", klen)) {
      v->cg_breakdown = 1;
    } else if (eq && klen == 15 && !strncmp(s, "inject-inverted", klen)) {
      const char *colon = memchr(eq + 1, ':', (size_t)(end - eq - 1));
      if (!colon || !parse_count(eq + 1, colon, &a) || a > 1 << 30 || !parse_count(colon + 1, end, &b))
        return ps_error(PS_EINPUT, "PARASOL_TEST_HOOKS: '%.*s' wants inject-inverted=RANK:INCREMENT",
                        (int)(end - s), s);
      v->inject_rank = (int)a;
      v->inject_inc = b;
    } else {
      return ps_error(PS_EINPUT, "PARASOL_TEST_HOOKS: '%.*s' is not kill-after=N, inject-inverted=RANK:INCREMENT or cg-breakdown",
                      (int)(end - s), s);
    }
    if (!*end) return 0;
    s = end + 1;   /* an empty hook (",," or a trailing comma) is refused as unknown */
  }
}

int env_read(void)
{
  ps_env v;
  memset(&v, 0, sizeof v);
  for (size_t k = 0; k < sizeof env_text / sizeof env_text[0]; k++)
    *(const char **)((char *)&v + env_text[k].off) = getenv(env_text[k].name);
  v.trace_newton = getenv("PARASOL_TRACE_NEWTON") != NULL;
  v.kill_after = -1;
  v.inject_rank = -1;
  int st = read_hooks(&v, getenv("PARASOL_TEST_HOOKS"));
  if (st) { v.kill_after = -1; v.inject_rank = -1; }
  the_env = v;
  env_done = 1;
  return st;
}

int env_on(const char *v) { return v && v[0] && strcmp(v, "0") != 0; }

const ps_env *env(void)
{
  if (!env_done) env_read();
  return &the_env;
}

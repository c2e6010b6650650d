/* topo.c: hwloc wrapper: machine and per-rank counts, OpenMP thread binding, the run
 * header's topology line and the oversubscription warning (see topo.h).
 *
 * Counting "available" objects: an object counts for this rank when its cpuset meets the
 * rank's cpuset, so a rank bound to one PU of a two-PU core still has one core. Machines
 * (or containers) where hwloc finds no core level count PUs as cores.
 */
#include "topo.h"

#include <hwloc.h>
#include <omp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "error.h"

struct topo {
  hwloc_topology_t h;
  hwloc_bitmap_t cpuset;   /* this rank's PUs */
  int synthetic;
};

int topo_create(topo **t, const char *synthetic)
{
  *t = NULL;
  topo *T = ps_calloc(1, sizeof *T);
  if (hwloc_topology_init(&T->h)) { free(T); return ps_error(PS_EINTERNAL, "hwloc: cannot initialize a topology"); }
  if (synthetic) {
    if (hwloc_topology_set_synthetic(T->h, synthetic)) {
      hwloc_topology_destroy(T->h);
      free(T);
      return ps_error(PS_EINPUT, "invalid synthetic topology '%s' (hwloc syntax, e.g. \"pack:2 core:4 pu:2\")",
                      synthetic);
    }
    T->synthetic = 1;
  }
  if (hwloc_topology_load(T->h)) {
    hwloc_topology_destroy(T->h);
    free(T);
    return ps_error(PS_EINTERNAL, "hwloc: cannot load the topology");
  }
  T->cpuset = hwloc_bitmap_alloc();
  hwloc_const_cpuset_t all = hwloc_topology_get_topology_cpuset(T->h);
  if (T->synthetic || hwloc_get_cpubind(T->h, T->cpuset, HWLOC_CPUBIND_PROCESS) ||
      hwloc_bitmap_iszero(T->cpuset))
    hwloc_bitmap_copy(T->cpuset, all);
  hwloc_bitmap_and(T->cpuset, T->cpuset, all);
  if (hwloc_bitmap_iszero(T->cpuset)) hwloc_bitmap_copy(T->cpuset, all);
  *t = T;
  return PS_OK;
}

void topo_destroy(topo **t)
{
  if (!t || !*t) return;
  hwloc_bitmap_free((*t)->cpuset);
  hwloc_topology_destroy((*t)->h);
  free(*t);
  *t = NULL;
}

int topo_set_cpuset(topo *t, const char *pu_list)
{
  hwloc_bitmap_t b = hwloc_bitmap_alloc();
  if (!pu_list || hwloc_bitmap_list_sscanf(b, pu_list)) {
    hwloc_bitmap_free(b);
    return ps_error(PS_EINPUT, "invalid PU list '%s' (e.g. \"0-3,8\")", pu_list ? pu_list : "(null)");
  }
  hwloc_bitmap_and(b, b, hwloc_topology_get_topology_cpuset(t->h));
  if (hwloc_bitmap_iszero(b)) {
    hwloc_bitmap_free(b);
    return ps_error(PS_EINPUT, "PU list '%s' selects no PU of this machine", pu_list);
  }
  hwloc_bitmap_copy(t->cpuset, b);
  hwloc_bitmap_free(b);
  return PS_OK;
}

int topo_is_synthetic(const topo *t) { return t->synthetic; }

/* objects of type that meet set (set NULL: all of them) */
static int count_meeting(const topo *t, hwloc_obj_type_t type, hwloc_const_cpuset_t set)
{
  int n = hwloc_get_nbobjs_by_type(t->h, type), k = 0;
  if (n <= 0) return 0;
  if (!set) return n;
  for (int i = 0; i < n; i++) {
    hwloc_obj_t o = hwloc_get_obj_by_type(t->h, type, (unsigned)i);
    if (o && o->cpuset && hwloc_bitmap_intersects(o->cpuset, set)) k++;
  }
  return k;
}

static void counts(const topo *t, hwloc_const_cpuset_t set, topo_counts *c)
{
  c->packages = count_meeting(t, HWLOC_OBJ_PACKAGE, set);
  c->numa = count_meeting(t, HWLOC_OBJ_NUMANODE, set);
  c->pus = count_meeting(t, HWLOC_OBJ_PU, set);
  c->cores = count_meeting(t, HWLOC_OBJ_CORE, set);
  if (c->cores == 0) c->cores = c->pus;
}

void topo_machine(const topo *t, topo_counts *c) { counts(t, NULL, c); }
void topo_available(const topo *t, topo_counts *c) { counts(t, t->cpuset, c); }

int topo_default_threads(const topo *t)
{
  const char *e = getenv("OMP_NUM_THREADS");
  if (e && *e) {
    char *end;
    long v = strtol(e, &end, 10);
    if (end != e && (*end == '\0' || *end == ',') && v > 0 && v < 100000) return (int)v;
  }
  topo_counts c;
  topo_available(t, &c);
  return c.cores > 0 ? c.cores : 1;
}

/* OMP_PLACES / OMP_PROC_BIND set to anything but "false": the runtime binds */
static const char *omp_binding_env(void)
{
  const char *p = getenv("OMP_PLACES"), *b = getenv("OMP_PROC_BIND");
  if (p && *p) return "OMP_PLACES";
  if (b && *b && strcmp(b, "false") && strcmp(b, "FALSE")) return "OMP_PROC_BIND";
  return NULL;
}

static void put_note(char *note, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void put_note(char *note, size_t n, const char *fmt, ...)
{
  if (!note || !n) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(note, n, fmt, ap);
  va_end(ap);
}

int topo_bind_threads(topo *t, int nthreads, char *note, size_t n)
{
  const char *env = omp_binding_env();
  if (env) {
    put_note(note, n, "binding: %s is set, the OpenMP runtime binds the threads (--bind skipped)", env);
    return 0;
  }
  if (t->synthetic) {
    put_note(note, n, "binding: synthetic topology, nothing to bind to");
    return 0;
  }
  if (nthreads < 1) nthreads = 1;
  int ncore_all = hwloc_get_nbobjs_by_type(t->h, HWLOC_OBJ_CORE);
  hwloc_obj_type_t unit = ncore_all > 0 ? HWLOC_OBJ_CORE : HWLOC_OBJ_PU;
  int nall = hwloc_get_nbobjs_by_type(t->h, unit), nc = 0;
  hwloc_bitmap_t *sets = ps_malloc(sizeof *sets * (size_t)(nall > 0 ? nall : 1));
  for (int i = 0; i < nall; i++) {
    hwloc_obj_t o = hwloc_get_obj_by_type(t->h, unit, (unsigned)i);
    if (!o || !o->cpuset || !hwloc_bitmap_intersects(o->cpuset, t->cpuset)) continue;
    sets[nc] = hwloc_bitmap_alloc();
    hwloc_bitmap_and(sets[nc], o->cpuset, t->cpuset);
    nc++;
  }
  int bound = 0;
  if (nc > 0) {
#pragma omp parallel num_threads(nthreads) reduction(+ : bound)
    {
      int i = omp_get_thread_num();
      bound += hwloc_set_cpubind(t->h, sets[i % nc], HWLOC_CPUBIND_THREAD) == 0;
    }
  }
  for (int i = 0; i < nc; i++) hwloc_bitmap_free(sets[i]);
  free(sets);
  if (bound < nthreads)
    put_note(note, n, "binding: only %d of %d threads could be bound (hwloc_set_cpubind failed)", bound, nthreads);
  else if (nthreads > nc)
    put_note(note, n, "binding: %d threads on %d cores of this rank: cores are shared", nthreads, nc);
  else
    put_note(note, n, "binding: %d threads, one core each (of %d in this rank's cpuset)", nthreads, nc);
  return bound == nthreads ? bound : 0;
}

static const char *plural(int k, const char *one, const char *many) { return k == 1 ? one : many; }

char *topo_summary(const topo *t, int ranks, int threads, int bind, char *buf, size_t n)
{
  topo_counts m, a;
  topo_machine(t, &m);
  topo_available(t, &a);
  if (ranks < 1) ranks = 1;
  if (threads < 1) threads = 1;
  const char *env = omp_binding_env();
  char bindtxt[96];
  if (env) snprintf(bindtxt, sizeof bindtxt, "binding by %s", env);
  else snprintf(bindtxt, sizeof bindtxt, "binding %s", bind ? "on (threads to cores)" : "off");
  int whole = hwloc_bitmap_isequal(t->cpuset, hwloc_topology_get_topology_cpuset(t->h));
  snprintf(buf, n, "topology: %d %s, %d %s, %d %s, %d NUMA %s%s; %d %s x %d %s, %d %s per rank%s, %s",
           m.packages, plural(m.packages, "package", "packages"), m.cores, plural(m.cores, "core", "cores"),
           m.pus, plural(m.pus, "PU", "PUs"), m.numa, plural(m.numa, "node", "nodes"),
           t->synthetic ? " (synthetic)" : "", ranks, plural(ranks, "rank", "ranks"), threads,
           plural(threads, "thread", "threads"), a.cores, plural(a.cores, "core", "cores"),
           whole && ranks > 1 ? " (unbound: cpusets overlap)" : "", bindtxt);
  return buf;
}

const char *topo_warning(const topo *t, int ranks, int threads, char *buf, size_t n)
{
  topo_counts m, a;
  topo_machine(t, &m);
  topo_available(t, &a);
  if (ranks < 1) ranks = 1;
  if (threads < 1) threads = 1;
  if (n) buf[0] = '\0';
  const char *wp = getenv("OMP_WAIT_POLICY");
  int passive = wp && (!strcmp(wp, "PASSIVE") || !strcmp(wp, "passive"));
  const char *remind = passive ? "OMP_WAIT_POLICY=PASSIVE is set, good"
                               : "set OMP_WAIT_POLICY=PASSIVE so that waiting threads sleep instead of spinning";
  long long want = (long long)ranks * threads;
  if (want > m.cores) {
    snprintf(buf, n, "warning: oversubscribed: %d %s x %d %s = %lld > %d %s; wall times will exceed "
             "CPU times; %s", ranks, plural(ranks, "rank", "ranks"), threads, plural(threads, "thread", "threads"),
             want, m.cores, plural(m.cores, "core", "cores"), remind);
    return buf;
  }
  if (threads > a.cores) {
    snprintf(buf, n, "warning: oversubscribed: %d threads but this rank's cpuset has %d %s (threads share "
             "them; give each rank more cores, e.g. mpirun --map-by slot:PE=%d, or --bind-to none); %s",
             threads, a.cores, plural(a.cores, "core", "cores"), threads, remind);
    return buf;
  }
  return NULL;
}

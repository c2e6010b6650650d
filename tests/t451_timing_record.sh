#!/bin/sh
# t451_timing_record: the timing JSON is a record of the run (issue 23), read with python3's
# json module: a 2-rank x 2-thread airbag run's file parses, and
#   - schema_version 2, "parasol" = PARASOL_VERSION of src/types.h (or what --version says),
#     "commit" a non-empty string;
#   - "date" UTC ISO 8601 (YYYY-MM-DDTHH:MM:SSZ) between the clock before and after the run;
#   - "host" = this machine's host name, "hosts" = 1;
#   - "command_line" = the arguments the run was given, in order;
#   - "mpi": "library" = the first line of what MPI_Get_library_version gives (checked against
#     "Open MPI v" + ompi_info's version where ompi_info exists), "standard" a version "M.m";
#   - "ranks" 2 and "threads" 2; "peak_rss_bytes" min <= avg <= max, each between 1 MiB and
#     16 GiB, equal to the min, mean and max of per_rank[].peak_rss_bytes;
#   - "load_average" three numbers >= 0, "cores" = the online processors (sysconf);
#   - "phase_calls" says what calls counts: Total and Initial acceleration calculation have 1
#     call, GMRES solver one per Newton iteration (= counts.newton_iterations); the phases come as docs/OUTPUT.md says: the eight Table 2 rows in the
#     study's order, then the nested phases each naming its Table 2 parent, Total last;
#   - every key of schema 1 is still there (the experiments' readers use them).
. tests/lib/common.sh
PY=python3
command -v "$PY" >/dev/null 2>&1 || { echo "python3 missing"; exit 77; }
"$PARASOL" gen airbag --n 8 --steps 10 > "$T/a.inp" || fail "gen"
before=$(date -u +%Y-%m-%dT%H:%M:%SZ)
OMP_WAIT_POLICY=PASSIVE timeout 120 mpirun --oversubscribe -np 2 "$PARASOL" run "$T/a.inp" --out "$T/o" \
  --threads 2 --quiet --timing-json "$T/t.json" > "$T/log" 2>&1 || { cat "$T/log"; fail "run failed"; }
after=$(date -u +%Y-%m-%dT%H:%M:%SZ)
version=$(sed -n 's/^#define PARASOL_VERSION "\(.*\)"$/\1/p' src/types.h)
[ -n "$version" ] || version=$("$PARASOL" --version 2>/dev/null | sed -n '1s/^parasol \([^ ,]*\).*/\1/p')
ompi=$(ompi_info --version 2>/dev/null | sed -n 's/^Open MPI v\([0-9.]*\).*/\1/p' | head -n 1)
"$PY" - "$T/t.json" "$before" "$after" "$version" "$(hostname)" "$ompi" "$PARASOL" "$T" <<'EOF_PY' || exit 1
import json, os, re, sys
path, before, after, version, host, ompi, exe, tmp = sys.argv[1:9]
cores = os.sysconf("SC_NPROCESSORS_ONLN")
bad = []
try:
    j = json.load(open(path))
except Exception as e:
    print("t451_timing_record: %s is not JSON: %s" % (path, e)); sys.exit(1)
def want(cond, msg):
    if not cond: bad.append(msg)
want(j.get("schema_version") == 2, "schema_version %r" % j.get("schema_version"))
want(j.get("parasol") == version, "parasol %r, PARASOL_VERSION %r" % (j.get("parasol"), version))
want(isinstance(j.get("commit"), str) and j["commit"], "commit %r" % j.get("commit"))
d = j.get("date")
want(isinstance(d, str) and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", d) and before <= d <= after,
     "date %r not in [%s, %s]" % (d, before, after))
want(j.get("host") == host and j.get("hosts") == 1, "host %r (%r hosts), hostname %r" % (j.get("host"), j.get("hosts"), host))
argv = [exe, "run", tmp + "/a.inp", "--out", tmp + "/o", "--threads", "2", "--quiet", "--timing-json", tmp + "/t.json"]
want(j.get("command_line") == argv, "command_line %r, ran %r" % (j.get("command_line"), argv))
mpi = j.get("mpi") or {}
lib = mpi.get("library")
want(isinstance(lib, str) and lib and "\n" not in lib, "mpi.library %r" % lib)
if ompi:
    want(isinstance(lib, str) and lib.startswith("Open MPI v" + ompi), "mpi.library %r, ompi_info says %s" % (lib, ompi))
want(isinstance(mpi.get("standard"), str) and re.fullmatch(r"\d+\.\d+", mpi["standard"]), "mpi.standard %r" % mpi.get("standard"))
want(j.get("ranks") == 2 and j.get("threads") == 2, "ranks %r x threads %r" % (j.get("ranks"), j.get("threads")))
rss, pr = j.get("peak_rss_bytes") or {}, j.get("per_rank") or []
per = [r.get("peak_rss_bytes") for r in pr]
if len(per) != 2 or not all(isinstance(v, (int, float)) for v in per):
    bad.append("per_rank peak_rss_bytes %r" % per)
else:
    want(rss.get("min") == min(per) and rss.get("max") == max(per) and abs(rss.get("avg", -1) - sum(per) / 2) <= 1,
         "peak_rss_bytes %r, per rank %r" % (rss, per))
    want(all(2**20 < v < 16 * 2**30 for v in per), "peak RSS out of range: %r" % per)
la = j.get("load_average")
want(isinstance(la, list) and len(la) == 3 and all(isinstance(v, (int, float)) and v >= 0 for v in la), "load_average %r" % la)
want(j.get("cores") == int(cores), "cores %r, nproc %s" % (j.get("cores"), cores))
want(isinstance(j.get("phase_calls"), str) and "start" in j["phase_calls"], "phase_calls %r" % j.get("phase_calls"))
ph = j.get("phases") or []
names = [p.get("name") for p in ph]
table2 = ["FE model setup", "Communication setup", "Newmark operation", "Matrices generation and assemblage",
          "GMRES solver", "Convergence check", "Input/output", "Initial acceleration calculation"]
want(names[:8] == table2, "first phases %r" % names[:8])
want(names[-1:] == ["Total"], "last phase %r" % names[-1:])
want(all(p.get("parent") in table2 for p in ph[8:-1]) and len(ph) > 9, "nested phases' parents %r" % [p.get("parent") for p in ph[8:-1]])
want(all(p.get("parent") is None for p in ph[:8]), "a Table 2 row has a parent")
calls = {p.get("name"): p.get("calls") for p in ph}
newton = (j.get("counts") or {}).get("newton_iterations")
want(calls.get("Total") == 1 and calls.get("Initial acceleration calculation") == 1 and
     calls.get("GMRES solver") == newton and newton > 0,
     "calls %r, %r Newton iterations" % ({k: calls.get(k) for k in ("Total", "Initial acceleration calculation", "GMRES solver")}, newton))
for k in ("ranks", "threads", "bind", "strategy", "precond", "forcing", "product", "tangent", "mass", "deck",
          "model", "dt", "steps", "phases", "counts", "per_rank"):
    want(k in j, "schema 1 key %s missing" % k)
for k in ("steps", "newton_iterations", "gmres_iterations", "messages", "bytes", "cutbacks"):
    want(k in (j.get("counts") or {}), "counts.%s missing" % k)
for p in ph:
    want(all(k in p for k in ("name", "calls", "cpu_min", "cpu_avg", "cpu_max", "wall_min", "wall_avg", "wall_max", "parent")),
         "phase %r lacks keys" % p.get("name"))
for b in bad:
    print("t451_timing_record:", b)
sys.exit(1 if bad else 0)
EOF_PY

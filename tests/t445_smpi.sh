#!/bin/sh
# t445_smpi: the SimGrid SMPI build (make smpi: build-smpi/parasol under smpirun, on
# experiments/speedup/platforms/cluster128.xml) against the Open MPI build, on a small airbag
# (gen airbag --n 8 --alpha -0.1, 10 steps, wrinkling) and the mixed cable-membrane-payload
# deck (tests/t420_mixed.inp), both with *SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12,
# FORCING=FIXED, --precond bjacobi, on 1, 2 and 4 ranks:
#   - every node history agrees with the Open MPI run on the same rank count to 1e-9 relative
#     (tests/lib/hist_cmp.sh), and the Newton iteration counts are equal: the simulated ranks, all
#     contexts of one host process, keep their file-scope state apart (SMPI's privatization);
#   - the simulated timing report: the JSON says its clock is simulated, the table's header
#     says SIMULATED, the Table 2 rows add up to 97-100.5 % of Total on the airbag and 93-100.5 %
#     on the mixed deck (CPU and wall, avg over ranks; its ~2 ms increments spend some 5 % in
#     the bookkeeping between the rows, 3.6 % in an Open MPI run's CPU), and the phase calls are
#     the Open MPI run's (every phase on 1-2 ranks, the Table 2 rows on 4);
#   - on 1 and 2 ranks the histories are the Open MPI run's byte for byte;
#   - --precond amg is refused with exit 64 (no hypre in that build), and so is --threads 2;
#   - build-smpi/burstclock.so (smpi.sh's BURST_CLOCK=wall) answers the CPU-time clocks with
#     the wall clock (a 0.2 s sleep advances CLOCK_THREAD_CPUTIME_ID by ~0.2 s under it, by ~0
#     without), and an SMPI run under it gives the same histories, byte for byte;
#   - with PARASOL_SMPI_WARM=1 (every element pass once untimed first) the mixed deck on 2
#     ranks gives the plain SMPI run's histories byte for byte and its phase calls;
#   - the reduced sweep of experiments/speedup/smpi.sh (tiny airbag and G12, P = 1, 2, 4, two
#     strategies) finishes with one CSV row per run, a Table-2 report per run, speed-ups whose
#     reference is the mean of each scene's two P = 1 runs, and plots with sidecars that
#     sha256sum -c accepts.
# Skipped (exit 77) without smpicc/smpirun (libsimgrid-dev) or without build-smpi/parasol.
PARASOL=${PARASOL:-build/parasol}
SMPI_PARASOL=${SMPI_PARASOL:-$(dirname "$PARASOL")/../build-smpi/parasol}
command -v smpirun >/dev/null 2>&1 && command -v smpicc >/dev/null 2>&1 ||
  { echo "skip: smpicc/smpirun not found (apt-get install libsimgrid-dev; tools/install-deps.sh does)"; exit 77; }
[ -x "$SMPI_PARASOL" ] || { echo "skip: $SMPI_PARASOL not built (make smpi)"; exit 77; }
case $PARASOL in /*) ;; *) PARASOL=$PWD/$PARASOL ;; esac
case $SMPI_PARASOL in /*) ;; *) SMPI_PARASOL=$PWD/$SMPI_PARASOL ;; esac
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
fail=0
err() { echo "t445_smpi: $*"; fail=1; }
pf=experiments/speedup/platforms/cluster128.xml
i=0; while [ $i -lt 4 ]; do echo "node-$i"; i=$((i + 1)); done > "$dir/hosts"
srun() { # NP ARGS...: the SMPI build on NP simulated ranks
  _np=$1; shift
  timeout 600 smpirun -np "$_np" -platform "$pf" -hostfile "$dir/hosts" --log=xbt_cfg.thr:warning \
    --log=smpi_config.thr:warning "$SMPI_PARASOL" "$@"
}
tight() { awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED" }' "$1"; }
"$PARASOL" gen airbag --n 8 --steps 10 --alpha -0.1 --print 1 > "$dir/a0.inp" || { echo "gen airbag failed"; exit 1; }
tight "$dir/a0.inp" > "$dir/a.inp"
tight tests/t420_mixed.inp > "$dir/m.inp"
. tests/lib/hist_cmp.sh   # cmp_hist A B TOL

# rows_share JSON FIELD: the Table 2 rows' FIELD (cpu_avg or wall_avg) summed, over Total's
rows_share() {
  awk -v f="\"$2\": " '/"name": / { n = $0; sub(/.*"name": "/, "", n); sub(/".*/, "", n)
      v = $0; k = index(v, f); if (!k) next; v = substr(v, k + length(f)); sub(/[,}].*/, "", v)
      par = ($0 ~ /"parent": null/); if (n == "Total") t = v; else if (par) s += v }
    END { if (t > 0) printf "%.4f", s / t; else print "none" }' "$1"
}
# calls JSON PATTERN: "name calls" of the phases whose JSON line matches PATTERN, one a line
calls() { grep -e "$2" "$1" | sed -n 's/.*"name": "\([^"]*\)", "calls": \([0-9]*\).*/\1 \2/p'; }

for d in a m; do
  for np in 1 2 4; do
    r="$dir/$d-r$np" s="$dir/$d-s$np"
    timeout 600 mpirun --oversubscribe -np $np "$PARASOL" run "$dir/$d.inp" --out "$r" --quiet --threads 1 \
      --precond bjacobi --timing-json "$r.json" > "$r.log" 2>&1 || { err "$d np=$np: Open MPI run failed (exit $?; 124: past 600 s)"; tail -5 "$r.log"; continue; }
    srun $np run "$dir/$d.inp" --out "$s" --precond bjacobi --timing-json "$s.json" > "$s.log" 2>&1 ||
      { err "$d np=$np: SMPI run failed (exit $?)"; tail -5 "$s.log"; continue; }
    for h in "$r"/history-*.csv; do
      b=$(basename "$h")
      res=$(cmp_hist "$h" "$s/$b" 1e-9) || err "$d np=$np $b: SMPI differs from Open MPI: $res"
      # one or two ranks: no reduction whose order could differ, so the same bits
      [ $np -gt 2 ] || cmp -s "$h" "$s/$b" || err "$d np=$np $b: SMPI not byte for byte Open MPI's"
    done
    nr=$(json_count "$r.json" newton_iterations); ns=$(json_count "$s.json" newton_iterations)
    [ -n "$nr" ] && [ "$nr" = "$ns" ] || err "$d np=$np: SMPI $ns Newton iterations, Open MPI $nr"
    grep -q '"clock": "simulated' "$s.json" || err "$d np=$np: the SMPI JSON does not say its clock is simulated"
    grep -q '"clock": "simulated' "$r.json" && err "$d np=$np: the Open MPI JSON says its clock is simulated"
    grep -q '^Timing: .*SIMULATED by SimGrid SMPI' "$s.log" || err "$d np=$np: the SMPI report header does not say SIMULATED"
    lo=0.97; [ $d = m ] && lo=0.93
    for f in cpu_avg wall_avg; do
      v=$(rows_share "$s.json" $f)
      awk -v v="$v" -v lo=$lo 'BEGIN { exit !(v >= lo && v <= 1.005) }' || err "$d np=$np: Table 2 rows are $v of Total ($f, simulated; bound $lo)"
    done
    # calls: every phase's on 1-2 ranks; the Table 2 rows' on 4 (where a GMRES solve may take
    # an iteration more or less: SMPI's and Open MPI's reductions add in other orders)
    sel=.; [ $np -gt 2 ] && sel='"parent": null'
    calls "$r.json" "$sel" > "$r.calls"; calls "$s.json" "$sel" > "$s.calls"
    cmp -s "$r.calls" "$s.calls" || { err "$d np=$np: phase calls differ (Open MPI < > SMPI)"; diff "$r.calls" "$s.calls" | head -6; }
  done
done

# the build's refusals: usage errors (exit 64) with the reason
srun 1 run "$dir/a.inp" --out "$dir/x" --quiet --precond amg > "$dir/amg.log" 2>&1; rc=$?
[ $rc -eq 64 ] && grep -q "without hypre" "$dir/amg.log" || { err "--precond amg: exit $rc"; tail -3 "$dir/amg.log"; }
srun 1 run "$dir/a.inp" --out "$dir/x" --quiet --threads 2 > "$dir/thr.log" 2>&1; rc=$?
[ $rc -eq 64 ] && grep -q "one thread per rank" "$dir/thr.log" || { err "--threads 2: exit $rc"; tail -3 "$dir/thr.log"; }

# the burst clock: CPU-time clocks answered by the wall clock, results unchanged
bc=$(dirname "$SMPI_PARASOL")/burstclock.so
if [ ! -f "$bc" ]; then err "$bc not built (make smpi)"
else
  slept() { python3 -c 'import time; t = time.clock_gettime(time.CLOCK_THREAD_CPUTIME_ID); time.sleep(0.2); print(time.clock_gettime(time.CLOCK_THREAD_CPUTIME_ID) - t)'; }
  w=$(LD_PRELOAD=$bc slept); c=$(slept)
  awk -v w="$w" -v c="$c" 'BEGIN { exit !(w >= 0.19 && w < 2 && c < 0.05) }' ||
    err "burstclock.so: a 0.2 s sleep advanced the thread CPU clock by $w s under it, $c s without"
  LD_PRELOAD=$bc srun 2 run "$dir/a.inp" --out "$dir/a-bc" --precond bjacobi > "$dir/a-bc.log" 2>&1 || err "SMPI under burstclock.so failed"
  for h in "$dir"/a-s2/history-*.csv; do
    cmp -s "$h" "$dir/a-bc/$(basename "$h")" || err "burstclock.so: $(basename "$h") differs from the plain SMPI run's"
  done
fi

# PARASOL_SMPI_WARM=1 (each element pass once untimed first): the same bits and the same
# phase calls as the plain SMPI run, so the untimed pass leaves no trace in the results or
# the timing module
if [ -s "$dir/m-s2.json" ]; then
  PARASOL_SMPI_WARM=1 srun 2 run "$dir/m.inp" --out "$dir/m-w2" --precond bjacobi --timing-json "$dir/m-w2.json" \
    > "$dir/m-w2.log" 2>&1 || err "SMPI with PARASOL_SMPI_WARM=1 failed"
  for h in "$dir"/m-s2/history-*.csv; do
    cmp -s "$h" "$dir/m-w2/$(basename "$h")" || err "PARASOL_SMPI_WARM=1: $(basename "$h") differs from the plain SMPI run's"
  done
  calls "$dir/m-w2.json" . > "$dir/m-w2.calls"
  cmp -s "$dir/m-s2.calls" "$dir/m-w2.calls" || { err "PARASOL_SMPI_WARM=1: phase calls differ (plain < > warm)"; diff "$dir/m-s2.calls" "$dir/m-w2.calls" | head -6; }
fi

# the reduced sweep: 2 scenes x 2 strategies x 3 rank counts = 12 runs
o="$dir/sweep"
OUT=$o RANKS="1 2 4" STRATEGIES="block weighted" AIRBAG_ARGS="--n 4 --steps 4" AIRBAG_START=2 \
  G12_ARGS="--gores 8 --radial 3 --line-elements 2 --steps 1 --auto 0" PARASOL=$PARASOL SMPI_PARASOL=$SMPI_PARASOL \
  timeout 900 sh experiments/speedup/smpi.sh > "$dir/sweep.log" 2>&1 || { err "smpi.sh reduced sweep failed"; tail -8 "$dir/sweep.log"; }
[ "$(tail -n +2 "$o/smpi.csv" 2>/dev/null | wc -l)" -eq 12 ] || err "smpi.sh: $(tail -n +2 "$o/smpi.csv" | wc -l) CSV rows, not 12"
[ "$(ls "$o"/runs/*.txt 2>/dev/null | wc -l)" -eq 12 ] || err "smpi.sh: not 12 reports in runs/"
for t in "$o"/runs/*.txt; do grep -q '^Total ' "$t" || err "smpi.sh: $(basename "$t") has no Table 2"; done
# the airbag's window: increments 3-4 resumed from the 1-rank checkpoint of increment 2 at
# every rank count (the report says so off 1 rank), so each airbag row counts 2 increments
awk -F, 'NR > 1 && $2 == "airbag" { n++; if ($5 != 2) bad = 1 } END { exit bad || n != 6 }' "$o/smpi.csv" ||
  err "smpi.sh: the airbag rows do not time increments 3-4 alone (AIRBAG_START=2)"
grep -q "written by 1 rank, resumed on 4" "$o/runs/airbag-weighted-4.txt" || err "smpi.sh: airbag P = 4 did not resume the start's checkpoint"
# speed-ups are against the mean of the scene's P = 1 runs: their T(P=1)/mean averages to 1
awk -F, 'NR > 1 && $4 == 1 { n[$2]++; r[$2] += 1 / $5; if ($14 != 2) bad = 1 }
  END { for (k in n) { m = r[k] / n[k]; if (m < 0.999 || m > 1.001) bad = 1 }; exit bad || length(n) != 2 }' "$o/speedup.csv" ||
  err "smpi.sh: the P = 1 runs are not the speed-ups' reference (mean of 1/S at P = 1 is not 1, or not 2 runs)"
if command -v gnuplot >/dev/null 2>&1; then
  for p in airbag-speedup airbag-balance g12-speedup g12-balance; do
    [ -s "$o/smpi-$p.png" ] || { err "smpi.sh: no smpi-$p.png"; continue; }
    (cd "$o" && sha256sum -c --quiet "smpi-$p.png.sha256") || err "smpi.sh: smpi-$p.png.sha256 does not check"
  done
fi
exit $fail

#!/bin/sh
# t422_tangent: Newton's matrices kept near convergence (*SOLVER, TANGENT=KEPT), and kept only
# while the states hold (TANGENT=AUTO, the default), change the work, not the answer.
# A 16x16 airbag (gen airbag --n 16 --steps 150: inflation from flat, then the settled bag)
# on 2 ranks, TANGENT=KEPT against TANGENT=FRESH:
#   - KEPT solves some corrections with kept matrices (kept_solves > 0), FRESH none;
#   - a kept solve really skips the matrices: every other solve follows an element pass with
#     matrices (matrix_passes + kept_solves >= GMRES solves), and KEPT makes fewer such passes
#     than FRESH (measured 452 against 568: the paths differ by a few Newton iterations, the
#     kept solves are 116);
#   - the centre histories agree to 1e-7 of their largest value at NEWTON TOL 1e-6
#     (the kept solves only happen where the residual is already inside the tolerance or a
#     settled increment's predictor is within 10 tolerances; measured 1.3e-8 with CG);
#   - the static Hencky disc gives the same centre deflection with both to 1e-8. Its runs
#     use --krylov gmres: with CG (the default) the disc's last solves meet the residual and
#     the correction tests at once, so no correction is left for kept matrices to solve.
# AUTO keeps where KEPT does unless a Gauss point or cable changed state since the matrices:
#   - where no state changes at a kept solve (this 16x16 bag, the taut Hencky disc) AUTO is
#     KEPT, bit for bit (histories cmp-identical, the same kept_solves);
#   - a 32x32 bag's first 40 increments (gen airbag --n 32 --steps 40) have a kept solve
#     after a state change: AUTO keeps fewer than KEPT (measured 45 against 46), and some
#     (> 0); its trace (PARASOL_TRACE_NEWTON=1) says why it took fresh ones; the two centre
#     histories agree to 1e-6 of the peak (measured 1.1e-8: the same Newton tolerance);
#   - a deck that does not ask (the default) is AUTO: kept_solves > 0 on the Hencky disc,
#     and the same history as TANGENT=AUTO.
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
fail=0
err() { echo "t422_tangent: $*"; fail=1; }
. tests/lib/hist_cmp.sh
calls() { sed -n "s/.*\"name\": \"$2\", \"calls\": *\([0-9]*\).*/\1/p" "$1"; }

"$PARASOL" gen airbag --n 16 --steps 150 --print 1 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
"$PARASOL" gen hencky --n 4 > "$dir/h.inp" || { echo "gen hencky failed"; exit 1; }
for t in KEPT FRESH AUTO; do
  awk -v t=$t '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, TANGENT=" t }' "$dir/a.inp" > "$dir/a-$t.inp"
  timeout 120 mpirun --oversubscribe -np 2 "$PARASOL" run "$dir/a-$t.inp" --out "$dir/o-$t" --quiet \
    --timing-json "$dir/$t.json" > "$dir/$t.log" 2>&1 || { err "$t run failed"; tail -5 "$dir/$t.log"; }
  awk -v t=$t '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, TANGENT=" t }' "$dir/h.inp" > "$dir/h-$t.inp"
  timeout 60 "$PARASOL" run "$dir/h-$t.inp" --krylov gmres --out "$dir/h-$t" --quiet > "$dir/h-$t.log" 2>&1 || err "hencky $t run failed"
done
timeout 60 "$PARASOL" run "$dir/h.inp" --krylov gmres --out "$dir/h-default" --quiet --timing-json "$dir/hd.json" > "$dir/hd.log" 2>&1 ||
  err "hencky default run failed"
n=$(json_count "$dir/hd.json" kept_solves); [ -n "$n" ] && [ "$n" -gt 0 ] || err "default (no TANGENT=): kept_solves '$n', want > 0 (AUTO)"
cmp -s "$dir/h-default/$(ls "$dir/h-default" | grep '^history-' | head -1)" "$dir/h-AUTO/$(ls "$dir/h-AUTO" | grep '^history-' | head -1)" ||
  err "hencky: the default and TANGENT=AUTO histories differ"
timeout 60 "$PARASOL" run "$dir/h.inp" --krylov gmres --out "$dir/h-cli" --quiet --tangent kept --timing-json "$dir/hk.json" > "$dir/hk.log" 2>&1 ||
  err "hencky --tangent kept run failed"
n=$(json_count "$dir/hk.json" kept_solves); [ -n "$n" ] && [ "$n" -gt 0 ] || err "hencky --tangent kept: kept_solves '$n', want > 0"
k=$(json_count "$dir/KEPT.json" kept_solves); [ -n "$k" ] && [ "$k" -gt 0 ] || err "KEPT: kept_solves '$k', want > 0"
n=$(json_count "$dir/FRESH.json" kept_solves); [ "$n" = 0 ] || err "FRESH: kept_solves '$n', want 0"
for t in KEPT FRESH; do
  mp=$(json_count "$dir/$t.json" matrix_passes)
  g=$(calls "$dir/$t.json" "GMRES solver")
  kk=$(json_count "$dir/$t.json" kept_solves)
  [ -n "$mp" ] && [ -n "$g" ] && [ $((mp + kk)) -ge "$g" ] || err "$t: matrix passes $mp + kept $kk < solves $g"
done
mk=$(json_count "$dir/KEPT.json" matrix_passes); mf=$(json_count "$dir/FRESH.json" matrix_passes)
[ -n "$mk" ] && [ -n "$mf" ] && [ "$mk" -lt "$mf" ] || err "matrix passes: KEPT $mk, FRESH $mf; want fewer with KEPT"
r=$(cmp_hist "$dir/o-KEPT/history-CENTER.csv" "$dir/o-FRESH/history-CENTER.csv" 1e-7) || err "airbag KEPT and FRESH differ: $r"
hk=$(ls "$dir"/h-KEPT/history-*.csv 2>/dev/null | head -1)
[ -n "$hk" ] || err "hencky: no history written"
[ -n "$hk" ] && { r=$(cmp_hist "$hk" "$dir/h-FRESH/$(basename "$hk")" 1e-8) || err "hencky KEPT and FRESH differ: $r"; }
# AUTO is KEPT where no state changes at a kept solve
for f in o-KEPT/history-CENTER.csv h-KEPT/$(basename "${hk:-none}"); do
  g=$(echo "$f" | sed 's/KEPT/AUTO/')
  cmp -s "$dir/$f" "$dir/$g" || err "AUTO and KEPT differ where no state changes: $f"
done
ka=$(json_count "$dir/AUTO.json" kept_solves)
[ "$ka" = "$k" ] || err "16x16 airbag: AUTO kept_solves '$ka', KEPT '$k'; want equal"
# ... and keeps fewer where a state changed since the matrices
"$PARASOL" gen airbag --n 32 --steps 40 --print 1 > "$dir/b.inp" || err "gen airbag --n 32 failed"
for t in kept auto; do
  PARASOL_TRACE_NEWTON=1 timeout 120 mpirun --oversubscribe -np 2 "$PARASOL" run "$dir/b.inp" --out "$dir/b-$t" --quiet \
    --tangent $t --timing-json "$dir/b-$t.json" > "$dir/b-$t.log" 2>&1 || { err "32x32 $t run failed"; tail -5 "$dir/b-$t.log"; }
done
bk=$(json_count "$dir/b-kept.json" kept_solves); ba=$(json_count "$dir/b-auto.json" kept_solves)
[ -n "$bk" ] && [ -n "$ba" ] && [ "$ba" -gt 0 ] && [ "$ba" -lt "$bk" ] ||
  err "32x32 airbag: kept_solves AUTO '$ba', KEPT '$bk'; want 0 < AUTO < KEPT"
grep -q "matrices: fresh (a state changed" "$dir/b-auto.log" || err "32x32 airbag: AUTO's trace does not say where it took fresh matrices"
grep -q "matrices: fresh (a state changed" "$dir/b-kept.log" && err "32x32 airbag: KEPT's trace has AUTO's line"
r=$(cmp_hist "$dir/b-kept/history-CENTER.csv" "$dir/b-auto/history-CENTER.csv" 1e-6) || err "32x32 airbag: AUTO and KEPT differ: $r"
exit $fail

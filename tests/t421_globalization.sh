#!/bin/sh
# t421_globalization: Newton's step control (*SOLVER, GLOBALIZATION=LM|BACKTRACK) changes the
# path, not the answer. A 16x16 airbag (gen airbag --n 16 --steps 30, inflation from flat,
# where Newton steps get rejected) on 2 ranks with NEWTON TOL=1e-9 in its step:
#   - with LM the timing JSON counts damped Newton solves (> 0: the weight was raised after a
#     rejected step), with BACKTRACK none;
#   - the centre histories agree to 1e-8 of their largest value;
#   - a static deck (gen hencky) never damps: LM weights the inertia diagonal, statics has none.
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
fail=0
err() { echo "t421_globalization: $*"; fail=1; }
. tests/lib/hist_cmp.sh

"$PARASOL" gen airbag --n 16 --steps 30 --print 1 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
"$PARASOL" gen hencky --n 4 > "$dir/h.inp" || { echo "gen hencky failed"; exit 1; }
for g in LM BACKTRACK; do
  awk -v g=$g '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-9, GLOBALIZATION=" g }' "$dir/a.inp" > "$dir/a-$g.inp"
  timeout 120 mpirun --oversubscribe -np 2 "$PARASOL" run "$dir/a-$g.inp" --out "$dir/o-$g" --quiet \
    --timing-json "$dir/$g.json" > "$dir/$g.log" 2>&1 || { err "$g run failed"; tail -5 "$dir/$g.log"; }
done
n=$(json_count "$dir/LM.json" damped_solves); [ -n "$n" ] && [ "$n" -gt 0 ] || err "LM: damped_solves '$n', want > 0"
n=$(json_count "$dir/BACKTRACK.json" damped_solves); [ "$n" = 0 ] || err "BACKTRACK: damped_solves '$n', want 0"
r=$(cmp_hist "$dir/o-LM/history-CENTER.csv" "$dir/o-BACKTRACK/history-CENTER.csv" 1e-8) || err "LM and BACKTRACK differ: $r"

"$PARASOL" run "$dir/h.inp" --out "$dir/oh" --quiet --timing-json "$dir/h.json" > "$dir/h.log" 2>&1 || err "hencky run failed"
n=$(json_count "$dir/h.json" damped_solves); [ "$n" = 0 ] || err "static hencky: damped_solves '$n', want 0"
exit $fail

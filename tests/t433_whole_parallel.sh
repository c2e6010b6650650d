#!/bin/sh
# t433_whole_parallel: `--balance whole` runs give the serial run's histories. Decks: a small
# G12 (gen g12 --gores 16 --radial 4 --line-elements 6, 2 fixed increments: M3D9, cables,
# payload masses; whole's partition differs from weighted's there, asserted from
# `parasol partition --csv`: fewer owned nodes on the fullest rank at 3 parts) and the mixed
# cable-membrane-payload deck of t420 (tests/t420_mixed.inp), each with *SOLVER, NEWTON
# TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED in its step. On 2 and 3 ranks (oversubscribed, 1
# thread each) with --balance whole:
#   - every node history that moves agrees with the 1-rank run to 1e-9 relative (max |difference|
#     over the whole history / max |u| of the history), same rows in the same order (hist_cmp.sh);
#   - the Newton iteration count of --timing-json equals the 1-rank count;
#   - the timing JSON names the strategy ("strategy": "whole").
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail=0
err() { echo "t433_whole_parallel: $*"; fail=1; }
. tests/lib/hist_cmp.sh   # cmp_hist A B TOL, json_count FILE KEY

tight() { awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED" }' "$1"; }
"$PARASOL" gen g12 --gores 16 --radial 4 --line-elements 6 --auto 0 --steps 2 --print 1 > "$dir/g.inp" ||
  { echo "gen g12 failed"; exit 1; }
tight "$dir/g.inp" > "$dir/g-tight.inp"
tight "$(dirname "$0")/t420_mixed.inp" > "$dir/m-tight.inp"

# whole and weighted make different partitions of the small G12 (else this test is t420's)
"$PARASOL" partition "$dir/g.inp" --parts 3 --strategy weighted,whole --csv > "$dir/q.csv" 2>/dev/null ||
  err "partition failed"
nodes() { awk -F, -v s="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "max_owned") c = i }
                              $1 == s { print $c }' "$dir/q.csv"; }
nw=$(nodes weighted); nh=$(nodes whole)
[ -n "$nw" ] && [ -n "$nh" ] && [ "$nh" -lt "$nw" ] ||
  err "small G12 at 3 parts: whole's fullest rank owns '$nh' nodes, weighted's '$nw' (expected fewer)"

for d in g m; do
  for np in 1 2 3; do
    o="$dir/$d-$np"
    timeout 300 mpirun --oversubscribe -np $np "$PARASOL" run "$dir/$d-tight.inp" --out "$o" --quiet \
      --threads 1 --balance whole --timing-json "$o.json" > "$o.log" 2>&1
    rc=$?
    if [ $rc -ne 0 ]; then
      err "$d np=$np: run failed (exit $rc; 124 = hung past 300 s)"; sed 's/^/    /' "$o.log" | tail -5; continue
    fi
    grep -q '"strategy": *"whole"' "$o.json" || err "$d np=$np: the timing JSON does not name strategy whole"
    [ $np -eq 1 ] && continue
    ncmp=0
    for h in "$dir/$d-1"/history-*.csv; do
      b=$(basename "$h")
      # a held node (G12's confluence) never moves: nothing to compare
      awk -F, 'NR > 1 && ($3 != 0 || $4 != 0 || $5 != 0) { m = 1 } END { exit !m }' "$h" || continue
      r=$(cmp_hist "$h" "$o/$b" 1e-9) || err "$d np=$np $b differs from np=1: $r"
      ncmp=$((ncmp + 1))
    done
    [ $ncmp -gt 0 ] || err "$d np=$np: no moving history compared"
    n1=$(json_count "$dir/$d-1.json" newton_iterations); nn=$(json_count "$o.json" newton_iterations)
    [ -n "$n1" ] && [ "$n1" = "$nn" ] || err "$d np=$np: $nn Newton iterations, np=1 has $n1"
  done
done
exit $fail

#!/bin/sh
# t420_parallel_serial: P = 1, 2, 3, 4 ranks (oversubscribed, 1 thread each) on a small airbag
# (gen airbag --n 8 --alpha -0.1, 10 steps, wrinkling), a coarse Hencky disc (gen hencky --n 4 --pressure 1000,
# static) and a mixed cable-membrane-payload deck (4x4 M3D4 canopy, 4 lines of 3 T3D2 to a confluence,
# a MASS payload; pressure, gravity, line drag: tests/t420_mixed.inp), each with *SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED
# in its step, with --precond amg on 1-4 ranks and --precond jacobi, bjacobi and twolevel on 1-3 ranks
# (jacobi with the element-by-element product, the others with the assembled one: the defaults),
# and jacobi with --product assembled on 1-3 ranks:
#   - every node history agrees with the 1-rank run of the same preconditioner to 1e-9 relative
#     (max |difference| over the whole history / max |u| of the history), same rows in the same order;
#   - the Newton iteration count ("newton_iterations" of --timing-json) equals the 1-rank count;
#   - amg, bjacobi, twolevel and jacobi with the assembled product agree with jacobi to 1e-9
#     relative on 1, 2 and 3 ranks
#     (twolevel's aggregates differ with the rank count: the partition splits them).
# (The Hencky load is raised to p a/(E t) = 1e-2 so that a 1e-10 residual is above round-off.)
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE
fail=0
err() { echo "t420_parallel_serial: $*"; fail=1; }

tight() { # deck -> deck with the tight solver line after each *STEP
  awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED" }' "$1"
}


# alpha pinned (the scene's default moved to -1/3): with it, one increment of the 8x8 bag ends
# within round-off of NEWTON TOL=1e-10 and 3 ranks take 57 Newton iterations against 58
"$PARASOL" gen airbag --n 8 --steps 10 --alpha -0.1 --print 1 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
"$PARASOL" gen hencky --n 4 --pressure 1000 > "$dir/h.inp" || { echo "gen hencky failed"; exit 1; }
cp "$(dirname "$0")/t420_mixed.inp" "$dir/m.inp" || exit 1
for d in a h m; do tight "$dir/$d.inp" > "$dir/$d-tight.inp"; done

. tests/lib/hist_cmp.sh   # cmp_hist A B TOL

for d in a h m; do
  for pc in jacobi amg bjacobi twolevel jacobi-asm; do
    nps="1 2 3"; [ $pc = amg ] && nps="1 2 3 4"   # issue 9 asks jacobi = amg on 1-3 ranks
    args="--precond $pc"; [ $pc = jacobi-asm ] && args="--precond jacobi --product assembled"
    for np in $nps; do
      o="$dir/$d-$pc-$np"
      timeout 60 mpirun --oversubscribe -np $np "$PARASOL" run "$dir/$d-tight.inp" --out "$o" --quiet \
        --threads 1 $args --timing-json "$o.json" > "$o.log" 2>&1
      rc=$?
      if [ $rc -ne 0 ]; then
        err "$d $pc np=$np: run failed (exit $rc; 124 = hung past 60 s)"; sed 's/^/    /' "$o.log" | tail -5; continue
      fi
      [ $np -eq 1 ] && continue
      for h in "$dir/$d-$pc-1"/history-*.csv; do
        b=$(basename "$h")
        r=$(cmp_hist "$h" "$o/$b" 1e-9) || err "$d $pc np=$np $b differs from np=1: $r"
      done
      n1=$(json_count "$dir/$d-$pc-1.json" newton_iterations); nn=$(json_count "$o.json" newton_iterations)
      [ -n "$n1" ] && [ "$n1" = "$nn" ] || err "$d $pc np=$np: $nn Newton iterations, np=1 has $n1"
    done
  done
  for np in 1 2 3; do
    for h in "$dir/$d-jacobi-$np"/history-*.csv; do
      [ -f "$h" ] || { err "$d np=$np: no jacobi history"; continue; }
      b=$(basename "$h")
      for pc in amg bjacobi twolevel jacobi-asm; do
        r=$(cmp_hist "$h" "$dir/$d-$pc-$np/$b" 1e-9) || err "$d np=$np $b: $pc differs from jacobi: $r"
      done
    done
  done
done
exit $fail

#!/bin/sh
# t430_threads: OpenMP thread-count independence, on a small airbag (gen airbag --n 8, 10 steps,
# wrinkling, history every step) and the mixed cable-membrane-payload deck tests/t420_mixed.inp:
#   - 1, 2 and 4 threads on one rank write byte-identical node histories (cmp), with both
#     preconditioners (jacobi, amg);
#   - with *SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12: 2 ranks x 2 threads and 1 rank x 4 threads
#     agree with 1 x 1 to 1e-9 relative (max |difference| / max |u| of the history).
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE
unset OMP_NUM_THREADS OMP_PLACES OMP_PROC_BIND
fail=0
err() { echo "t430_threads: $*"; fail=1; }

"$PARASOL" gen airbag --n 8 --steps 10 --print 1 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
cp "$(dirname "$0")/t420_mixed.inp" "$dir/m.inp" || exit 1
for d in a m; do
  awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12" }' "$dir/$d.inp" > "$dir/$d-tight.inp"
done

run() { # out np threads deck [args]
  o=$1; np=$2; th=$3; deck=$4; shift 4
  timeout 60 mpirun --oversubscribe -np "$np" "$PARASOL" run "$deck" --out "$o" --quiet --threads "$th" "$@" > "$o.log" 2>&1
  rc=$?
  [ $rc -eq 0 ] || { err "$(basename "$deck") np=$np threads=$th $*: exit $rc (124: hung)"; sed 's/^/    /' "$o.log" | tail -5; }
  return $rc
}

. tests/lib/hist_cmp.sh   # cmp_hist A B TOL

# bitwise: 1, 2, 4 threads on one rank (plain process, no mpirun needed)
for d in a m; do
  for pc in jacobi amg; do
    for th in 1 2 4; do
      o="$dir/$d-$pc-t$th"
      timeout 60 "$PARASOL" run "$dir/$d.inp" --out "$o" --quiet --threads $th --precond $pc > "$o.log" 2>&1
      rc=$?
      [ $rc -eq 0 ] || { err "$d $pc threads=$th: exit $rc"; sed 's/^/    /' "$o.log" | tail -5; continue; }
      [ $th -eq 1 ] && continue
      for h in "$dir/$d-$pc-t1"/history-*.csv; do
        b=$(basename "$h")
        cmp -s "$h" "$o/$b" || err "$d $pc: $b with $th threads is not byte-identical to 1 thread ($(cmp "$h" "$o/$b" 2>&1 | head -1))"
      done
    done
  done
done

# hybrid: 2 x 2 and 1 x 4 against 1 x 1, tight tolerances
for d in a m; do
  run "$dir/$d-1x1" 1 1 "$dir/$d-tight.inp" || continue
  for cfg in "2 2" "1 4"; do
    set -- $cfg
    o="$dir/$d-${1}x$2"
    run "$o" "$1" "$2" "$dir/$d-tight.inp" || continue
    for h in "$dir/$d-1x1"/history-*.csv; do
      b=$(basename "$h")
      r=$(cmp_hist "$h" "$o/$b" 1e-9) || err "$d ${1}x$2: $b differs from 1x1: $r"
    done
  done
done
exit $fail

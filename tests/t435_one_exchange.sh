#!/bin/sh
# t435_one_exchange: GMRES in element mode with one interface sum per product (the default
# with jacobi and bjacobi on more than one rank; src/comm.c comm_sum, operator.c
# op_apply_sum) gives the bits of the two-exchange product (PARASOL_EXCHANGE=two: localize x,
# globalize y), and posts fewer messages. On a small wrinkling airbag (gen airbag --n 8,
# 10 increments), t420's mixed cable-membrane-payload deck (4 lines to a confluence, a
# payload) and a small G12 (16 gores, 2 increments) on 2, 3 and 4 ranks (oversubscribed),
# bjacobi and jacobi:
#   - every history, energy.csv and increments.csv is byte-identical to the two-exchange run's,
#     and so are the Newton and GMRES iteration counts;
#   - the same with every shared node summed through its owner (PARASOL_SUM_DIRECT=1: the
#     hubs' second round for all of them) and with nodes of more than 2 holders as hubs
#     (PARASOL_SUM_DIRECT=2: the confluence and the G12 vent and apex rings on 3-4 ranks);
#   - the default posts fewer messages than the two-exchange product on the airbag and G12
#     at 3 and 4 ranks, and fewer than PARASOL_SUM_DIRECT=1 and 2 on the airbag there (so the
#     hubs' second round did run in those).
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
fail=0
err() { echo "t435_one_exchange: $*"; fail=1; }
json_count() { sed -n "s/.*\"$2\": *\([0-9][0-9]*\).*/\1/p" "$1" | head -1; }

"$PARASOL" gen airbag --n 8 --steps 10 --alpha -0.1 --print 1 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
"$PARASOL" gen g12 --gores 16 --radial 6 --line-elements 4 --steps 2 --auto 0 > "$dir/g.inp" || { echo "gen g12 failed"; exit 1; }
cp "$(dirname "$0")/t420_mixed.inp" "$dir/m.inp" || exit 1

run() { # NAME NP PRECOND [VAR=VALUE]: one run into $dir/NAME
  o="$dir/$1"
  env ${4:-T435=1} timeout 120 mpirun --oversubscribe -np "$2" "$PARASOL" run "$dir/${1%%-*}.inp" --out "$o" --quiet \
    --threads 1 --precond "$3" --timing-json "$o.json" > "$o.log" 2>&1 ||
    { err "$1: run failed (exit $?; 124 = hung past 120 s)"; sed 's/^/    /' "$o.log" | tail -5; return 1; }
}

for d in a m g; do
  for pc in bjacobi jacobi; do
    [ $d = g ] && [ $pc = jacobi ] && continue   # point Jacobi on G12's fabric: thousands of iterations
    for np in 2 3 4; do
      b=$d-$pc-$np
      run "$b-two" $np $pc PARASOL_EXCHANGE=two || continue
      for v in one d1 d2; do
        case $v in one) e=T435=1 ;; d1) e=PARASOL_SUM_DIRECT=1 ;; d2) e=PARASOL_SUM_DIRECT=2 ;; esac
        run "$b-$v" $np $pc $e || continue
        for f in "$dir/$b-two"/*.csv; do
          cmp -s "$f" "$dir/$b-$v/$(basename "$f")" || err "$b $v: $(basename "$f") differs from the two-exchange run's"
        done
        for c in newton_iterations gmres_iterations; do
          x=$(json_count "$dir/$b-two.json" $c); y=$(json_count "$dir/$b-$v.json" $c)
          [ -n "$x" ] && [ "$x" = "$y" ] || err "$b $v: $c $y, two exchanges $x"
        done
      done
      mt=$(json_count "$dir/$b-two.json" messages); mo=$(json_count "$dir/$b-one.json" messages)
      echo "  $b: messages $mo (one exchange) against $mt (two)"
      if [ $np -ge 3 ] && [ $d != m ]; then
        [ -n "$mo" ] && [ -n "$mt" ] && [ "$mo" -lt "$mt" ] || err "$b: $mo messages, not fewer than two exchanges' $mt"
      fi
      if [ $np -ge 3 ] && [ $d = a ]; then   # the owners' second round ran: more messages
        for v in d1 d2; do
          mv=$(json_count "$dir/$b-$v.json" messages)
          [ -n "$mv" ] && [ "$mv" -gt "$mo" ] || err "$b $v: $mv messages, the hub route not taken (default $mo)"
        done
      fi
    done
  done
done
[ $fail -eq 0 ] && echo "t435_one_exchange: ok"
exit $fail

# t802_collective_failure: on 4 ranks, one rank meets an inverted element (fault injected
# on rank 2 at increment 3): every rank cuts back together, the run completes, counts one
# cut-back, and agrees with the serial run that had the same injection on its only rank.
. tests/lib/common.sh
"$PARASOL" gen airbag --n 8 --steps 6 --print 1 > "$T/bag.inp" || fail gen
PARASOL_TEST_HOOKS=inject-inverted=0:3 "$PARASOL" run "$T/bag.inp" --quiet --out "$T/s" --timing-json "$T/s.json" || fail "serial"
PARASOL_TEST_HOOKS=inject-inverted=2:3 timeout 120 mpirun --oversubscribe -np 4 "$PARASOL" run "$T/bag.inp" --quiet --out "$T/p" \
  --timing-json "$T/p.json" || fail "4-rank run with a sick rank did not complete"
[ "$(json_count "$T/p.json" cutbacks)" -eq 1 ] || fail "4 ranks: cut-backs $(json_count "$T/p.json" cutbacks), expected 1"
[ "$(json_count "$T/s.json" cutbacks)" -eq 1 ] || fail "serial: cut-backs $(json_count "$T/s.json" cutbacks), expected 1"
paste -d, "$T/s/history-CENTER.csv" "$T/p/history-CENTER.csv" | tail -n +2 | awk -F, '
  { if ($1 != $6 || $2 != $7) { print "row mismatch: " $0; exit 1 }
    for (c = 3; c <= 5; c++) { d = $c - $(c + 5); if (d < 0) d = -d; s = $c < 0 ? -$c : $c; if (s > m) m = s; if (d > e) e = d } }
  END { if (e > 1e-6 * m) { print "serial vs 4 ranks differ by " e " (max " m ")"; exit 1 } }' || fail "histories"
exit 0

# t801_cutback: a static step too large for Newton with *SOLVER, MAX ITER=4 completes by
# halving the increment and gives the small-step answer; a step that can never converge
# exits 2 naming the step and the reason, writes the last converged state, and writes no
# history row for an unconverged state.
. tests/lib.sh
D=tests/decks/solver/vcable_maxiter4.inp
"$PARASOL" run "$D" --quiet --out "$T/big" --timing-json "$T/big.json" || fail "cut-back run failed"
cb=$(json_count "$T/big.json" cutbacks)
[ "$cb" -gt 0 ] || fail "expected cut-backs, got '$cb'"
sed 's/MAX ITER=4/MAX ITER=20/; s/^1, 1$/0.01, 1/' "$D" > "$T/small.inp"
"$PARASOL" run "$T/small.inp" --quiet --out "$T/small" --timing-json "$T/small.json" || fail "small-step run"
[ "$(json_count "$T/small.json" cutbacks)" -eq 0 ] || fail "small steps needed cut-backs"
a=$(last_row "$T/big/history-KINK.csv"); b=$(last_row "$T/small/history-KINK.csv")
[ "$(echo "$a" | cut -d, -f1)" = 1 ] || fail "big run did not reach t=1: $a"
for c in 3 5; do
  close "$(echo "$a" | cut -d, -f$c)" "$(echo "$b" | cut -d, -f$c)" 1e-6 || fail "answers differ: $a vs $b"
done
# MAX ITER=1 can never satisfy the displacement criterion: a numerical failure
sed 's/MAX ITER=4/MAX ITER=1/' "$D" > "$T/never.inp"
"$PARASOL" run "$T/never.inp" --quiet --out "$T/never" 2> "$T/err"
rc=$?
[ $rc -eq 2 ] || fail "unconvergeable step: exit $rc, expected 2"
grep -q "step 1 at t=0: Newton did not converge after 10 cut-backs" "$T/err" || fail "message: $(cat "$T/err")"
grep -q "last converged state written to $T/never/checkpoint-00000000.bin" "$T/err" || fail "no last-good state: $(cat "$T/err")"
[ -f "$T/never/checkpoint-00000000.bin" ] || fail "checkpoint file missing"
[ "$(wc -l < "$T/never/history-KINK.csv")" -eq 1 ] || fail "rows written for unconverged states"
exit 0

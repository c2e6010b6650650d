# t801_cutback: a static step too large for Newton with *SOLVER, MAX ITER=4 completes by
# halving the increment and gives the small-step answer; a step that can never converge
# exits 2 naming the step and the reason, writes the last converged state, and writes no
# history row for an unconverged state; with MAX ITER=1 on a problem Newton solves in one
# iteration, Δt grows back after a (forced) cut-back.
. tests/lib/common.sh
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
# MAX ITER=1 where one Newton iteration is enough (a point mass under a gravity load that grows
# linearly in time: linear, and the predictor is not already exact): a cut-back forced at
# increment 3 halves Δt, 3 easy increments later it doubles back: 20 steps take ~23 increments,
# not the 38 of an increment that stays halved (an increment of 1 iteration counts as easy)
cat > "$T/fall.inp" <<'EOF'
*HEADING
free fall, MAX ITER=1
*NODE
7, 1.0, 2.0, 3.0
*ELEMENT, TYPE=MASS, ELSET=P
1, 7
*MASS, ELSET=P
2.5
*AMPLITUDE, NAME=GROW
0, 0, 1, 1
*STEP
*SOLVER, MAX ITER=1
*DYNAMIC, ALPHA=-0.1, DIRECT
0.01, 0.2
*DLOAD, AMPLITUDE=GROW
P, GRAV, 9.81, 0, 0, -1
*END STEP
EOF
PARASOL_TEST_HOOKS=inject-inverted=0:3 "$PARASOL" run "$T/fall.inp" --quiet --out "$T/fall" --timing-json "$T/fall.json" \
  || fail "free fall with MAX ITER=1 and one forced cut-back did not complete"
[ "$(json_count "$T/fall.json" cutbacks)" -eq 1 ] || fail "free fall: cut-backs $(json_count "$T/fall.json" cutbacks), expected 1"
inc=$(json_count "$T/fall.json" steps)
[ "$inc" -ge 21 ] && [ "$inc" -le 26 ] || fail "free fall, MAX ITER=1: $inc increments for 20 steps (dt did not grow back)"
exit 0

#!/bin/sh
# t444_test_hooks: the test hooks fire from PARASOL_TEST_HOOKS only (src/env.c,
# docs/ENVIRONMENT.md): kill-after=N kills the run after its N-th increment (no rows beyond);
# look-alike variables (PARASOL_KILL_AFTER, PARASOL_INJECT_INVERTED, a hook in PARASOL_HOOKS)
# change nothing (the histories byte for byte); a
# PARASOL_TEST_HOOKS that does not parse is bad input (exit 1, the variable and the text named)
# before any output is written.
. tests/lib/common.sh
{ oscillator_model; cat <<'EOF_STEP'
*NODE PRINT, NSET=END, FREQUENCY=1
U
*STEP
*DYNAMIC, DIRECT
0.01, 0.1
*END STEP
EOF_STEP
} > "$T/o.inp"
run() { OMP_NUM_THREADS=1 "$PARASOL" run "$T/o.inp" --quiet --threads 1 "$@"; }
run --out "$T/ref" || fail "the plain run failed"
[ "$(grep -c . "$T/ref/history-END.csv")" -eq 11 ] || fail "the plain run's history has not 10 rows"
PARASOL_KILL_AFTER=3 PARASOL_INJECT_INVERTED=0:2 PARASOL_HOOKS=kill-after=3 run --out "$T/old" ||
  fail "a look-alike variable stopped the run"
cmp "$T/ref/history-END.csv" "$T/old/history-END.csv" || fail "a look-alike variable changed the history"
cmp "$T/ref/increments.csv" "$T/old/increments.csv" || fail "a look-alike variable changed the increments"
PARASOL_TEST_HOOKS=kill-after=3 run --out "$T/k" 2> /dev/null && fail "kill-after=3: the run exited 0"
[ "$(grep -c . "$T/k/history-END.csv")" -eq 4 ] || fail "kill-after=3: $(grep -c . "$T/k/history-END.csv") lines, not the header and 3 rows"
for bad in 'kill-after=x' 'kill-after=-1' 'kill-after=' 'inject-inverted=1' 'inject-inverted=a:3' 'bogus=1' 'kill-after=3,'; do
  rc=0
  PARASOL_TEST_HOOKS=$bad run --out "$T/bad" > "$T/b.out" 2> "$T/b.err" || rc=$?
  [ $rc -eq 1 ] || fail "PARASOL_TEST_HOOKS=$bad: exit $rc, not 1"
  grep -q "^parasol: PARASOL_TEST_HOOKS: '" "$T/b.err" || fail "PARASOL_TEST_HOOKS=$bad: $(cat "$T/b.err")"
  [ -e "$T/bad" ] && fail "PARASOL_TEST_HOOKS=$bad: the run wrote its output"
done
exit 0

# t800_checkpoint: a run killed with SIGKILL and restarted from its checkpoint ends bitwise
# equal (histories, frames, pvd) to the uninterrupted run with the same ranks and
# checkpoint settings, serial and on 2 ranks, and on 2 ranks with Newton's matrices kept
# (--tangent kept) across a checkpoint of the settled bag (increment 180 of 200, where
# nearly every increment solves with kept matrices: a checkpoint forgets them, the
# continuing run too, so both go on alike); only the last two checkpoints are kept; a
# 2-rank checkpoint resumed on 1 rank and a 1-rank one on 2 say so and end within 1e-7
# (relative to the largest displacement) of the uninterrupted run on the new rank count,
# with the same rows, and the resumed frames name only pieces that exist, the 2-rank
# pieces past the checkpoint removed; a checkpoint from another deck is refused with a
# clear message.
. tests/lib/common.sh
. tests/lib/hist_cmp.sh
"$PARASOL" gen airbag --n 8 --steps 24 --print 1 --output-frequency 4 > "$T/bag.inp" || fail "gen"
for np in 1 2; do
  run="mpirun --oversubscribe -np $np $PARASOL run $T/bag.inp --quiet --checkpoint-every 5"
  $run --out "$T/full$np" || fail "np=$np uninterrupted run"
  PARASOL_TEST_HOOKS=kill-after=13 $run --out "$T/cut$np" 2>/dev/null && fail "np=$np: the killed run exited 0"
  n=$(ls "$T/cut$np"/checkpoint-*.bin | wc -l)
  [ "$n" -eq 2 ] || fail "np=$np: $n checkpoints kept, expected 2"
  [ -f "$T/cut$np/checkpoint-00000010.bin" ] || fail "np=$np: no checkpoint at increment 10"
  $run --out "$T/cut$np" --restart "$T/cut$np/checkpoint-00000010.bin" || fail "np=$np restart"
  cmp "$T/full$np/history-CENTER.csv" "$T/cut$np/history-CENTER.csv" || fail "np=$np: histories differ"
  cmp "$T/full$np/run.pvd" "$T/cut$np/run.pvd" || fail "np=$np: run.pvd differs"
  for f in "$T/full$np"/frames/*; do cmp "$f" "$T/cut$np/frames/$(basename "$f")" || fail "np=$np: $f differs"; done
  rows=$(($(wc -l < "$T/full$np/history-CENTER.csv") - 1))
  [ "$rows" -eq 48 ] || fail "np=$np: $rows history rows, expected 24 increments x 2 nodes"
done
# kept matrices across a checkpoint of the settled bag
"$PARASOL" gen airbag --n 8 --steps 200 --print 1 > "$T/long.inp" || fail "gen long"
run="mpirun --oversubscribe -np 2 $PARASOL run $T/long.inp --quiet --checkpoint-every 20 --tangent kept"
$run --out "$T/kfull" --timing-json "$T/kept.json" || fail "kept: uninterrupted run"
PARASOL_TEST_HOOKS=kill-after=185 $run --out "$T/kcut" 2>/dev/null && fail "kept: the killed run exited 0"
$run --out "$T/kcut" --restart "$T/kcut/checkpoint-00000180.bin" || fail "kept: restart"
cmp "$T/kfull/history-CENTER.csv" "$T/kcut/history-CENTER.csv" || fail "kept: histories differ after the restart"
k=$(sed -n 's/.*"kept_solves": *\([0-9]*\).*/\1/p' "$T/kept.json")
[ -n "$k" ] && [ "$k" -gt 0 ] || fail "--tangent kept: kept_solves '$k', want > 0 (else the case tests nothing)"
# another rank count: the histories agree to the solver's tolerance, not bit for bit
for pair in "2 1" "1 2"; do
  set -- $pair; from=$1; to=$2
  cp -r "$T/full$from" "$T/x$from$to"
  mpirun --oversubscribe -np "$to" "$PARASOL" run "$T/bag.inp" --out "$T/x$from$to" \
    --restart "$T/x$from$to/checkpoint-00000015.bin" > "$T/log" 2>&1 || fail "$from -> $to ranks: restart: $(tail -3 "$T/log")"
  grep -q "written by $from rank.*, resumed on $to" "$T/log" || fail "$from -> $to ranks: no note of the rank counts"
  cmp_hist "$T/full$to/history-CENTER.csv" "$T/x$from$to/history-CENTER.csv" 1e-7 > "$T/cmp" \
    || fail "$from -> $to ranks: the history is not the $to-rank run's to 1e-7: $(cat "$T/cmp")"
  for v in "$T/x$from$to"/frames/*.pvtu; do
    for piece in $(sed -n 's/.*Source="\([^"]*\)".*/\1/p' "$v"); do
      [ -f "$T/x$from$to/frames/$piece" ] || fail "$from -> $to ranks: $(basename "$v") names a missing $piece"
    done
  done
done
[ -f "$T/x21/frames/frame-000003-r0001.vtu" ] || fail "2 -> 1 ranks: a piece of a frame before the checkpoint went"
ls "$T/x21/frames" | grep -q 'frame-00000[4-6]-r0001' && fail "2 -> 1 ranks: pieces past the checkpoint left: $(ls "$T/x21/frames")"
# refusals
sed 's/^1, -0.1524, -0.1524, 0$/1, -0.1525, -0.1524, 0/' "$T/bag.inp" > "$T/other.inp"
cmp -s "$T/bag.inp" "$T/other.inp" && fail "could not make a different deck"
"$PARASOL" run "$T/other.inp" --quiet --out "$T/y" --restart "$T/cut1/checkpoint-00000020.bin" 2> "$T/err"
[ $? -eq 1 ] || fail "a checkpoint of another deck: exit code not 1"
grep -q "different deck" "$T/err" || fail "other-deck message: $(cat "$T/err")"
exit 0

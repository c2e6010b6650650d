# t805_restart_histories: a restart rebuilds each history from its own rows (issue 24, item 2).
# (a) kill at 25, restart from 10 killed at 15: the restart removed checkpoint 20 (newer than
#     10), so "--restart checkpoint-20" is a missing file; the same checkpoint put back is
#     refused, rows missing, and nothing is changed; the restart from 10 then gives the
#     uninterrupted run's history and increment log byte for byte, never a NUL; a fresh run
#     into that OUT removes the checkpoints of later increments at its first;
# (b) the two *NODE PRINT blocks swapped before a restart: "a different deck", nothing
#     changed; with the deck as it was, both histories equal the uninterrupted run's;
# (c) 65 *NODE PRINT requests (more than the checkpoint's 64 recorded sizes): the exit-2
#     checkpoint restarts (with a *SOLVER that converges: solver options may change) to
#     the uninterrupted run's 65 histories;
# (e) a set printed only in step 2, restarted from step 1, back to its header and on (and
# a fresh run does not append to an earlier run's file of it);
# a cut last row is dropped; a NUL byte before the checkpoint's time, a line of 5000
# characters, a row whose time is not a number, a missing history or a foreign header is refused with "FILE:LINE" or the file's name and changes nothing.
. tests/lib/common.sh
P=$PARASOL
"$P" gen airbag --n 4 --steps 30 --print 1 > "$T/a1.inp" || fail gen
# a second history: MIDPOINTS every 2 increments, after CENTER's request
sed 's/^\*END STEP$/*NODE PRINT, NSET=MIDPOINTS, FREQUENCY=2\nU\n*END STEP/' "$T/a1.inp" > "$T/a.inp"
[ "$(grep -c '^\*NODE PRINT' "$T/a.inp")" -eq 2 ] || fail "could not add the second *NODE PRINT"
R="$P run $T/a.inp --quiet --checkpoint-every 10"
$R --out "$T/full" || fail "uninterrupted run"
has_nul() { [ "$(tr -d '\000' < "$1" | wc -c)" -ne "$(wc -c < "$1")" ]; }
same_outputs() { # dir: histories and increment log equal to the uninterrupted run's
  for f in history-CENTER.csv history-MIDPOINTS.csv increments.csv; do
    has_nul "$1/$f" && fail "$1/$f holds NUL bytes"
    cmp "$T/full/$f" "$1/$f" || fail "$1/$f differs from the uninterrupted run's"
  done
}

# (a) the stale checkpoint of the issue's reproduction
o=$T/a
PARASOL_TEST_HOOKS=kill-after=25 $R --out "$o" 2> /dev/null && fail "(a) the run killed at 25 exited 0"
cp "$o/checkpoint-00000020.bin" "$T/c20.bin"
PARASOL_TEST_HOOKS=kill-after=15 $R --out "$o" --restart "$o/checkpoint-00000010.bin" 2> /dev/null && fail "(a) the restart killed at 15 exited 0"
[ -e "$o/checkpoint-00000020.bin" ] && fail "(a) the restart from 10 left checkpoint 20 (newer) in place"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(a) a restart from the removed checkpoint exited 0"
grep -q "cannot read checkpoint $o/checkpoint-00000020.bin: No such file" "$T/err" || fail "(a) message: $(cat "$T/err")"
cp "$T/c20.bin" "$o/checkpoint-00000020.bin"
md5sum "$o"/*.csv > "$T/sums"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err"
[ $? -eq 1 ] || fail "(a) the stale checkpoint 20: exit code not 1"
grep -q "cannot resume $o/history-CENTER.csv: it holds [0-9]* bytes up to t = 0.002.*rows are missing" "$T/err" \
  || fail "(a) stale checkpoint message: $(cat "$T/err")"
md5sum -c --quiet "$T/sums" || fail "(a) the refused restart changed an output"
$R --out "$o" --restart "$o/checkpoint-00000010.bin" || fail "(a) restart from 10"
same_outputs "$o"
# a fresh run into that OUT, killed at 12: its first checkpoint (10) removed the previous
# run's of later increments (20, 30)
PARASOL_TEST_HOOKS=kill-after=12 $R --out "$o" 2> /dev/null && fail "(a) the fresh run killed at 12 exited 0"
[ "$(cd "$o" && ls checkpoint-*)" = "checkpoint-00000010.bin" ] || fail "(a) a fresh run left $(cd "$o" && ls checkpoint-* | tr '\n' ' ')"

# (b) *NODE PRINT lines swapped between the runs
o=$T/b
PARASOL_TEST_HOOKS=kill-after=25 $R --out "$o" 2> /dev/null && fail "(b) the killed run exited 0"
awk '/^\*NODE PRINT, NSET=CENTER/ { c = $0; getline; c = c "\n" $0; next }
     /^\*END STEP/ { print c } { print }' "$T/a.inp" > "$T/swap.inp"
[ "$(grep '^\*NODE PRINT' "$T/swap.inp" | head -1 | grep -c MIDPOINTS)" -eq 1 ] || fail "(b) could not swap the requests"
md5sum "$o"/*.csv > "$T/sums"
"$P" run "$T/swap.inp" --quiet --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err"
[ $? -eq 1 ] || fail "(b) swapped requests: exit code not 1"
grep -q "written for a different deck (model fingerprint differs" "$T/err" || fail "(b) message: $(cat "$T/err")"
md5sum -c --quiet "$T/sums" || fail "(b) the refused restart changed an output"
# a row cut by the kill (no newline) is dropped
printf '0.0025999,13,1.5' >> "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" || fail "(b) restart with the deck as it was"
same_outputs "$o"

# damaged, missing or foreign histories are refused before anything is cut
o=$T/d
PARASOL_TEST_HOOKS=kill-after=25 $R --out "$o" 2> /dev/null && fail "(d) the killed run exited 0"
cp "$o/history-CENTER.csv" "$T/center.csv"
{ head -n 5 "$T/center.csv"; printf '\000\000\000'; tail -n +6 "$T/center.csv"; } > "$o/history-CENTER.csv"
md5sum "$o"/*.csv > "$T/sums"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(d) a history with NULs restarted"
grep -q "history-CENTER.csv:6: a NUL byte: the file is damaged" "$T/err" || fail "(d) NUL message: $(cat "$T/err")"
md5sum -c --quiet "$T/sums" || fail "(d) the refused restart changed an output"
{ head -n 2 "$T/center.csv"; head -c 5000 /dev/zero | tr '\000' 7; echo; tail -n +4 "$T/center.csv"; } > "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(d) a 5000-character line restarted"
grep -q "history-CENTER.csv:3: a line longer than 4096 characters" "$T/err" || fail "(d) long-line message: $(cat "$T/err")"
{ head -n 3 "$T/center.csv"; echo "0.0003x,13,0,0,0"; tail -n +5 "$T/center.csv"; } > "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(d) a malformed row restarted"
grep -q "history-CENTER.csv:4: not a row parasol writes here ('0.0003x,13,0,0,0')" "$T/err" || fail "(d) row message: $(cat "$T/err")"
rm "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(d) a missing history restarted"
grep -q "cannot resume $o/history-CENTER.csv: the file is missing" "$T/err" || fail "(d) missing message: $(cat "$T/err")"
{ echo "t,x"; tail -n +2 "$T/center.csv"; } > "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" 2> "$T/err" && fail "(d) a foreign header restarted"
grep -q "history-CENTER.csv:1: the header does not start with 'time,node'" "$T/err" || fail "(d) header message: $(cat "$T/err")"
cp "$T/center.csv" "$o/history-CENTER.csv"
$R --out "$o" --restart "$o/checkpoint-00000020.bin" || fail "(d) restart with the history put back"
same_outputs "$o"

# (e) two steps, MIDPOINTS printed only in the second: killed in step 2, restarted from a
# step-1 checkpoint, the step-2 file goes back to its header and both histories and the log
# equal the uninterrupted run's
awk '{ print } /^\*END STEP/ && !done { done = 1
       print "*STEP, NLGEOM\n*DYNAMIC, ALPHA=-0.3333333333333333, DIRECT\n0.0001, 0.002"
       print "*NODE PRINT, NSET=CENTER, FREQUENCY=1\nU\n*NODE PRINT, NSET=MIDPOINTS, FREQUENCY=3\nU, RF\n*END STEP" }' \
  "$T/a1.inp" > "$T/two.inp"
R2="$P run $T/two.inp --quiet --checkpoint-every 20"
# an earlier run's step-2 file in OUT: the fresh run must not append to it
mkdir -p "$T/two_full"
printf 'time,node,u1,u2,u3,rf1,rf2,rf3\n9,9,9,9,9,9,9,9\n' > "$T/two_full/history-MIDPOINTS.csv"
$R2 --out "$T/two_full" || fail "(e) uninterrupted two-step run"
grep -q '^9,9,' "$T/two_full/history-MIDPOINTS.csv" && fail "(e) a fresh run appended to an earlier run's history"
PARASOL_TEST_HOOKS=kill-after=45 $R2 --out "$T/two" 2> /dev/null && fail "(e) the killed run exited 0"
[ "$(wc -l < "$T/two/history-MIDPOINTS.csv")" -gt 1 ] || fail "(e) the killed run printed no step-2 row"
$R2 --out "$T/two" --restart "$T/two/checkpoint-00000020.bin" || fail "(e) restart from step 1"
for f in history-CENTER.csv history-MIDPOINTS.csv increments.csv; do
  cmp "$T/two_full/$f" "$T/two/$f" || fail "(e) $f differs from the uninterrupted run's"
done
[ "$(head -n 1 "$T/two/history-MIDPOINTS.csv")" = "time,node,u1,u2,u3,rf1,rf2,rf3" ] || fail "(e) step-2 header"

# (c) 65 requests, restarted from the exit-2 checkpoint
{
  sed -n '1,/^\*MATERIAL/p' "$T/a1.inp" | sed '$d'
  for k in $(seq 1 65); do echo "*NSET, NSET=S$k"; echo $((k % 20 + 1)); done
  sed -n '/^\*MATERIAL/,/^\*DYNAMIC/p' "$T/a1.inp" | sed '$d'
  echo "*SOLVER, MAX ITER=1, NEWTON TOL=1e-14"
  sed -n '/^\*DYNAMIC/,$p' "$T/a1.inp" | sed '/^\*NODE PRINT/,/^U$/d;/^\*END STEP/d;s/^0.0001, 0.003$/0.0001, 0.0005/'
  for k in $(seq 1 65); do echo "*NODE PRINT, NSET=S$k"; echo U; done
  echo "*END STEP"
} > "$T/fail.inp"
grep -v '^\*SOLVER, MAX ITER=1' "$T/fail.inp" > "$T/ok.inp"
"$P" run "$T/ok.inp" --quiet --out "$T/c65" || fail "(c) uninterrupted run"
"$P" run "$T/fail.inp" --quiet --out "$T/c" 2> "$T/err"
[ $? -eq 2 ] || fail "(c) MAX ITER=1 did not stop the run with exit 2: $(cat "$T/err")"
"$P" run "$T/ok.inp" --quiet --out "$T/c" --restart "$T/c/checkpoint-00000000.bin" || fail "(c) restart with 65 histories"
for k in $(seq 1 65); do
  cmp "$T/c65/history-S$k.csv" "$T/c/history-S$k.csv" || fail "(c) history-S$k.csv differs"
done
[ "$(wc -l < "$T/c/history-S65.csv")" -eq 6 ] || fail "(c) history-S65.csv: $(wc -l < "$T/c/history-S65.csv") lines, expected 6"
exit 0

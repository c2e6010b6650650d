# t806_history_full_disk: a history never ends in a cut row and never lacks its header
# (issue 24, item 7). On a 256 KiB tmpfs, *NODE PRINT, NSET=ALL fills the disk: exit 1 with
# "cannot write …/history-ALL.csv: No space left on device", and the file holds whole
# increments only (its rows a multiple of the node count, each with 5 fields, the last byte a
# newline), no .tmp left. A run killed before its first row (FREQUENCY=5, killed after
# increment 2) leaves the header line and nothing else. Needs root for the mount (else skip).
. tests/lib/common.sh
D=$T/disk
mkdir -p "$D"
mount -t tmpfs -o size=256k tmpfs "$D" 2> /dev/null || { echo "cannot mount a tmpfs here (needs root)"; exit 77; }
trap 'umount "$D" 2> /dev/null; rm -rf "$T"' EXIT
"$PARASOL" gen airbag --n 8 --steps 200 --print 1 | sed 's/^\*NODE PRINT, NSET=CENTER, FREQUENCY=1$/*NODE PRINT, NSET=ALL, FREQUENCY=1/' > "$T/all.inp"
grep -q '^\*NODE PRINT, NSET=ALL' "$T/all.inp" || fail "could not print ALL"
nnode=$(awk '/^\*NODE, NSET=ALL/ { on = 1; next } /^\*/ { on = 0 } on { n++ } END { print n }' "$T/all.inp")
"$PARASOL" run "$T/all.inp" --quiet --out "$D/o" 2> "$T/err"
[ $? -eq 1 ] || fail "a full disk: exit code not 1 ($(cat "$T/err"))"
grep -q "cannot write $D/o/history-ALL.csv: No space left on device" "$T/err" || fail "full-disk message: $(cat "$T/err")"
h=$D/o/history-ALL.csv
rows=$(($(wc -l < "$h") - 1))
[ "$rows" -gt 0 ] || fail "no row written before the disk filled"
[ $((rows % nnode)) -eq 0 ] || fail "$rows rows of $nnode nodes: an increment was left half written"
[ "$(tail -c 1 "$h" | od -An -c | tr -d ' ')" = '\n' ] || fail "the history does not end with a whole row"
awk -F, 'NR > 1 && NF != 5 { bad++ } END { exit bad > 0 }' "$h" || fail "a row without its 5 fields"
[ "$(head -n 1 "$h")" = "time,node,u1,u2,u3" ] || fail "header: $(head -n 1 "$h")"
ls "$D/o" | grep -q '\.tmp$' && fail ".tmp left behind: $(ls "$D/o")"
# killed before the first printed row
sed 's/^\*NODE PRINT, NSET=ALL, FREQUENCY=1$/*NODE PRINT, NSET=ALL, FREQUENCY=5/' "$T/all.inp" > "$T/five.inp"
PARASOL_TEST_HOOKS=kill-after=2 "$PARASOL" run "$T/five.inp" --quiet --out "$T/k" 2> /dev/null && fail "the killed run exited 0"
[ "$(cat "$T/k/history-ALL.csv")" = "time,node,u1,u2,u3" ] || fail "killed before its first row: '$(head -c 200 "$T/k/history-ALL.csv")'"
[ "$(wc -c < "$T/k/history-ALL.csv")" -eq 19 ] || fail "killed before its first row: $(wc -c < "$T/k/history-ALL.csv") bytes, expected the 19 of the header"
exit 0

# t803_unwritable: an output directory that cannot be made or written gives a clear message
# and exit 1 before any work; a run that asks for no output writes nothing at all.
. tests/lib/common.sh
"$PARASOL" gen airbag --n 4 --steps 2 --print 1 > "$T/bag.inp" || fail gen
touch "$T/file"
for out in "$T/file/sub" /proc/parasol-no-such/out; do
  "$PARASOL" run "$T/bag.inp" --quiet --out "$out" 2> "$T/err"
  [ $? -eq 1 ] || fail "--out $out: exit code not 1"
  grep -q "cannot write to output directory '$out'" "$T/err" || fail "--out $out message: $(cat "$T/err")"
done
"$PARASOL" gen airbag --n 4 --steps 2 | sed '/^\*NODE PRINT/,/^U$/d' > "$T/quiet.inp"
grep -q "NODE PRINT" "$T/quiet.inp" && fail "could not strip the history request"
( cd "$T" && "$PARASOL" run quiet.inp --quiet --out nothing ) || fail "run without outputs"
[ ! -e "$T/nothing" ] || fail "a run that asked for no output created its directory"
exit 0

# t112_partition_hostile: `parasol partition` and the weights reader under hostile input
# (issue 24 items 1 and 9, and the --parts list length): on an 8-element deck a report
# over 20 part counts (9..28) with every strategy, and over 200 with block, exits 0 with a
# note for every part count it cannot split to and a row for every other (the notes under
# the table overran a fixed buffer: SIGSEGV); a 257-entry --parts list is a list; a
# --parts entry out of range names the rule; --weights /dev/zero is refused at once with
# its line and byte (it was read forever), a weights file with a NUL byte likewise, and
# one of more than 1 MiB of valid lines.
. tests/lib/common.sh
"$PARASOL" gen airbag --n 2 --steps 2 > "$T/a2.inp" || fail "gen"
"$PARASOL" partition "$T/a2.inp" --parts "$(seq -s, 9 28)" --strategy all > "$T/all.txt" 2> "$T/err"
rc=$?
[ $rc -eq 0 ] || fail "--parts 9..28 --strategy all: exit $rc ($(tail -3 "$T/err"))"
n=$(grep -c ' parts skipped: cannot split 8 elements over' "$T/all.txt")
[ "$n" -eq 160 ] || fail "--strategy all, 9..28 parts: $n notes, expected 8 strategies x 20"
grep -q '^sfc at 28 parts skipped: cannot split 8 elements over 28 ranks$' "$T/all.txt" || fail "the last note is missing"
"$PARASOL" partition "$T/a2.inp" --parts "$(seq -s, 1 200)" --strategy block > "$T/block.txt" 2> "$T/err"
rc=$?
[ $rc -eq 0 ] || fail "--parts 1..200 --strategy block: exit $rc ($(tail -3 "$T/err"))"
n=$(grep -c '^block  *[0-9]' "$T/block.txt")
[ "$n" -eq 8 ] || fail "--parts 1..200: $n block rows, expected 8 (1..8 parts)"
n=$(grep -c '^block at [0-9]* parts skipped' "$T/block.txt")
[ "$n" -eq 192 ] || fail "--parts 1..200: $n notes, expected 192 (9..200 parts)"
"$PARASOL" partition "$T/a2.inp" --parts "$(seq -s, 1 257 | sed 's/[0-9][0-9]*/2/g')" --strategy block --csv > "$T/csv.txt" 2> "$T/err" \
  || fail "a 257-entry --parts list: $(cat "$T/err")"
n=$(grep -c '^block,2,' "$T/csv.txt")
[ "$n" -eq 257 ] || fail "a 257-entry --parts list: $n rows, expected 257"
"$PARASOL" partition "$T/a2.inp" --parts 2,0 --strategy block > /dev/null 2> "$T/err" && fail "--parts 2,0 accepted"
grep -q "integers in 1..1000000, got '2,0'" "$T/err" || fail "--parts 2,0: $(cat "$T/err")"
# the weights reader
timeout 20 "$PARASOL" partition "$T/a2.inp" --parts 2 --strategy weighted --weights /dev/zero > /dev/null 2> "$T/err"
rc=$?
[ $rc -eq 1 ] || fail "--weights /dev/zero: exit $rc, expected 1 (124: it hung)"
grep -q "/dev/zero:1: byte 0x00 at column 1: a weights file is plain text" "$T/err" || fail "--weights /dev/zero: $(cat "$T/err")"
printf 'M3D4 1480\nM3D3 3\000400\n' > "$T/nul.txt"
"$PARASOL" partition "$T/a2.inp" --parts 2 --strategy weighted --weights "$T/nul.txt" > /dev/null 2> "$T/err" && fail "a weights file with a NUL accepted"
grep -q "nul.txt:2: byte 0x00 at column 7" "$T/err" || fail "a weights file with a NUL: $(cat "$T/err")"
awk 'BEGIN { for (i = 0; i < 120000; i++) print "M3D4 1480" }' > "$T/big.txt"
"$PARASOL" partition "$T/a2.inp" --parts 2 --strategy weighted --weights "$T/big.txt" > /dev/null 2> "$T/err" && fail "a 1.2 MB weights file accepted"
grep -q "big.txt:[0-9]*: larger than 1048576 bytes: not a weights file" "$T/err" || fail "a large weights file: $(cat "$T/err")"
exit 0

# t608_catenary_extremes: gen catenary at the ends of the double range (issue 24 item 10).
# A chain of 1.2e-170 m over 1e-170 m writes finite numbers, sags (node 2 below the
# supports) and parses (it wrote "2, -nan, 0, -nan"); options whose chain cannot be
# represented (1e-300 m, 1e-300 N/m: the tension underflows) are refused with exit 1 and
# write no deck; no nan or inf ever reaches the output.
. tests/lib/common.sh
"$PARASOL" gen catenary --n 2 --span 1e-170 --length 1.2e-170 > "$T/tiny.inp" 2> "$T/err" || fail "tiny chain: $(cat "$T/err")"
grep -qi 'nan\|inf' "$T/tiny.inp" && fail "tiny chain: $(grep -i 'nan\|inf' "$T/tiny.inp" | head -2)"
z=$(sed -n 's/^2, \(.*\), 0, \(.*\)$/\2/p' "$T/tiny.inp")
awk -v z="$z" 'BEGIN { exit !(z + 0 < 0 && z + 0 > -1e-170) }' || fail "tiny chain: node 2 at z = '$z', expected a sag in (-1e-170, 0)"
"$PARASOL" partition "$T/tiny.inp" --parts 1 --strategy block > /dev/null 2> "$T/err" || fail "tiny chain does not parse: $(cat "$T/err")"
"$PARASOL" gen catenary --n 3 --span 1e-300 --length 1.2e-300 --weight 1e-300 > "$T/none.inp" 2> "$T/err"
rc=$?
[ $rc -eq 1 ] || fail "an unrepresentable chain: exit $rc, expected 1"
grep -q "gen catenary: these options give no representable chain" "$T/err" || fail "an unrepresentable chain: $(cat "$T/err")"
[ -s "$T/none.inp" ] && fail "an unrepresentable chain: a deck was written"
exit 0

# t510_gmsh_hencky: a deck gmsh wrote, read as it is (tests/fixtures/gmsh: disc.geo, the
# disc.inp that `gmsh -2 -format inp` made of it, and hencky.inp, which *INCLUDEs it and adds
# the material, sections, support and load). Asserts: the model has as many nodes, CPS3 and
# T3D2 elements as disc.inp's blocks hold; one warning names TYPE=CPS3 at disc.inp's line;
# the clamped disc's centre deflection under p a/(E t) = 1e-4 is Hencky's
# w0 = 0.65344 a (p a/(E t))^(1/3) within 1 % (measured: 0.03 %; a read from the rim
# nodes); without the rim's *SOLID SECTION the error names gmsh's set, its line in disc.inp and
# the hint. Where gmsh 4.8 is installed, disc.geo still makes disc.inp.
. tests/lib/common.sh
F=tests/fixtures/gmsh
"$PARASOL" run "$F/hencky.inp" --out "$T/o" --threads 1 > "$T/out" 2> "$T/err" || fail "run: $(cat "$T/err")"
# counts: data lines of each *NODE / *ELEMENT block of disc.inp
count() { awk -v kw="$1" 'toupper($0) ~ /^\*/ { on = (toupper($0) ~ kw) ; next } on && NF { n++ } END { print n + 0 }' "$F/disc.inp"; }
nn=$(count '^\*NODE$'); ntri=$(count 'TYPE=CPS3'); nbar=$(count 'TYPE=T3D2')
grep -q "model: $nn nodes, $((ntri + nbar)) elements (M3D3 $ntri, M3D4 0, M3D9 0, T3D2 $nbar, MASS 0)" "$T/out" ||
  fail "model line $(grep 'model:' "$T/out"), disc.inp has $nn nodes, $ntri CPS3, $nbar T3D2"
line=$(grep -n -i '^\*ELEMENT, *type=CPS3' "$F/disc.inp" | cut -d: -f1)
[ "$(grep -c 'warning:' "$T/err")" = 1 ] || fail "want one warning: $(cat "$T/err")"
grep -q "^parasol: warning: $F/disc.inp:$line: TYPE=CPS3 (a plane-stress triangle) is read as M3D3, a membrane" "$T/err" ||
  fail "warning: $(cat "$T/err")"
# a = mean radius of the RIM nodes (the *NSET after gmsh's elements)
a=$(awk 'toupper($0) ~ /^\*NODE$/ { on = 1; next } /^\*/ { on = 0 } on { sub(/,$/, ""); split($0, f, ","); x[f[1] + 0] = f[2]; y[f[1] + 0] = f[3] }
         toupper($0) ~ /^\*NSET, *NSET=RIM/ { rim = 1; next } /^\*/ { rim = 0 }
         rim { n = split($0, f, ","); for (i = 1; i <= n; i++) if (f[i] ~ /[0-9]/) { k = f[i] + 0; s += sqrt(x[k]^2 + y[k]^2); c++ } }
         END { printf "%.17g", s / c }' "$F/disc.inp")
close "$a" 0.1 1e-12 || fail "rim radius $a, want 0.1"
w=$(last_row "$T/o/history-CENTER.csv" | cut -d, -f5)
t=$(last_row "$T/o/history-CENTER.csv" | cut -d, -f1)
close "$t" 1 1e-12 || fail "last history row at t = $t, want the step end 1"
w0=$(awk -v a="$a" 'BEGIN { printf "%.17g", 0.65344 * a * exp(log(10 * a / (1e8 * 1e-4)) / 3) }')
close "$w" "-$w0" 0.01 || fail "centre deflection u3 = $w m, Hencky -$w0 m: beyond 1 %"
# the Physical Curve without a section: one message with gmsh's set and the hint
sed -e "s|INPUT=disc.inp|INPUT=$PWD/$F/disc.inp|" -e '/^\*SOLID SECTION/,/^1e-8/d' "$F/hencky.inp" > "$T/nosec.inp"
"$PARASOL" run "$T/nosec.inp" --out "$T/o2" > /dev/null 2> "$T/err2"
rc=$?
[ $rc -eq 1 ] || fail "no rim section: exit $rc, want 1"
bline=$(($(grep -n -i '^\*ELEMENT, *type=T3D2' "$F/disc.inp" | cut -d: -f1) + 1))
eid=$(sed -n "${bline}p" "$F/disc.inp" | cut -d, -f1)
grep -q "disc.inp:$bline: element set 'Line1' ($nbar T3D2 elements from element $eid, also in 'RIM') has no section: give it a \*SOLID SECTION; gmsh writes each Physical Curve as T3D2 line elements" "$T/err2" ||
  fail "no rim section: $(cat "$T/err2")"
if command -v gmsh > /dev/null 2>&1 && gmsh --version 2>&1 | grep -q '^4\.8\.'; then
  (cd "$T" && cp "$OLDPWD/$F/disc.geo" . && gmsh -2 -format inp -setnumber Mesh.SaveGroupsOfNodes 1 disc.geo -o disc.inp > gmsh.log 2>&1) ||
    fail "gmsh: $(tail -3 "$T/gmsh.log")"
  cmp -s "$T/disc.inp" "$F/disc.inp" || fail "disc.geo no longer makes the committed disc.inp (gmsh $(gmsh --version 2>&1))"
fi
exit 0

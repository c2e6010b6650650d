# t429_absurd: Newton never accepts a state far from equilibrium, and an absurd answer stops.
#  - the airbag at dt = 1000 s (one increment): the predictor is ~1e6 m away, so the reference
#    force is huge and a residual 1e-3 below NEWTON TOL of it once let Newton accept u3 = 3e6 m
#    with a last correction half the increment; now the correction must be small too: the run
#    ends with exit 2 and a reason, and its history holds no row; into a 600-character --out the
#    reason still ends with the whole checkpoint path;
#  - a free 1 kg mass 1 m from a fixed node, pushed by a constant force F: the displacement is
#    F t^2 / 2 exactly (Newmark is exact under a constant acceleration), within the limit of
#    1000 times the model's size from the mean displacement (F = 1e3 N: 500 m, spread 250 m)
#    the run completes and matches to 1e-12; at F = 1e6 N the nodes spread past 1000 m by
#    t = 0.045 s: exit 2 with that reason, and no printed row beyond the limit;
#  - the 2x2 airbag at BAG, P, 1e12 (issue 24): the bag blows up to tens of metres in a
#    microsecond, its perimeter drawn onto the axis, and its sheets pass through each other; it
#    once ran to the end (exit 0, |u| ~ 0.1 m, a different answer for each increment). Now the
#    closed surface's collapse and inversion are absurd (docs/THEORY.md "Absurd states"): exit 2
#    with the reason on 1 and 2 ranks, and the history's last row is the last converged state
#    (the time of the reason), none after it.
. tests/lib/common.sh
"$PARASOL" gen airbag --n 2 --steps 1 --dt 1000 --print 1 > "$T/a.inp" || fail "gen airbag"
"$PARASOL" run "$T/a.inp" --quiet --out "$T/a" 2> "$T/a.err"; rc=$?
[ "$rc" = 2 ] || fail "dt = 1000 s: exit $rc (want 2): $(cat "$T/a.err")"
grep -q "step 1 at t=0: .* after .* cut-backs" "$T/a.err" || fail "dt = 1000 s: reason: $(cat "$T/a.err")"
awk -F, 'NR > 1 && $1 > 0 { print "row past t = 0: " $0; exit 1 }' "$T/a/history-CENTER.csv" ||
  fail "dt = 1000 s: a row was written"
# the same failure into a 600-character output directory: the reason ends with the whole
# checkpoint path (a 256-byte reason once cut it off)
long=$T/$(printf 'd%.0s' $(seq 1 200))/$(printf 'e%.0s' $(seq 1 200))/$(printf 'f%.0s' $(seq 1 200))
"$PARASOL" run "$T/a.inp" --quiet --out "$long" 2> "$T/long.err"; rc=$?
[ "$rc" = 2 ] || fail "long --out: exit $rc (want 2)"
grep -qF "last converged state written to $long/checkpoint-00000000.bin" "$T/long.err" ||
  fail "long --out: the reason lost the checkpoint path: $(tail -c 200 "$T/long.err")"
[ -s "$long/checkpoint-00000000.bin" ] || fail "long --out: no checkpoint"
mass_deck() {
  printf '*NODE, NSET=ALL\n1, 0, 0, 0\n2, 1, 0, 0\n*NSET, NSET=FREE\n2\n'
  printf '*ELEMENT, TYPE=MASS, ELSET=BODY\n1, 2\n*MASS, ELSET=BODY\n1.0\n*BOUNDARY\n1, 1, 3\n'
  printf '*NODE PRINT, NSET=FREE\nU\n*STEP\n*DYNAMIC, ALPHA=0, DIRECT\n0.1, 1.0\n*CLOAD\n2, 1, %s\n*END STEP\n' "$1"
}
mass_deck 1e3 > "$T/m3.inp"
"$PARASOL" run "$T/m3.inp" --quiet --out "$T/m3" || fail "F = 1e3: run failed"
awk -F, 'NR > 1 { n++; u = 500 * $1 * $1; d = $3 - u; if (d < 0) d = -d
                  if (d > 1e-12 * (u > 1 ? u : 1)) { printf "t %s: u1 %.17g, F t^2/2 %.17g\n", $1, $3, u; exit 1 } }
         END { if (n != 10) { print n " rows"; exit 1 } }' "$T/m3/history-FREE.csv" || fail "F = 1e3: u != F t^2 / 2"
mass_deck 1e6 > "$T/m6.inp"
"$PARASOL" run "$T/m6.inp" --quiet --out "$T/m6" 2> "$T/m6.err"; rc=$?
[ "$rc" = 2 ] || fail "F = 1e6: exit $rc (want 2)"
grep -q "nodes spread beyond 1000 times the model's size" "$T/m6.err" || fail "F = 1e6: reason: $(cat "$T/m6.err")"
# the spread from the mean is u1 / 2 (the fixed node at 0): no row may pass 1000 m
awk -F, 'NR > 1 && $3 / 2 > 1000 { print "row past the limit: " $0; exit 1 }' "$T/m6/history-FREE.csv" ||
  fail "F = 1e6: an absurd row was written"
"$PARASOL" gen airbag --n 2 --steps 50 --print 1 | sed 's/^BAG, P, .*/BAG, P, 1e12/' > "$T/p.inp" || fail "gen airbag"
grep -q '^BAG, P, 1e12$' "$T/p.inp" || fail "P = 1e12: no pressure line to change"
for np in 1 2; do
  timeout 120 mpirun --oversubscribe -np $np "$PARASOL" run "$T/p.inp" --quiet --out "$T/p$np" 2> "$T/p$np.err"; rc=$?
  [ "$rc" = 2 ] || fail "P = 1e12, $np ranks: exit $rc (want 2): $(cat "$T/p$np.err")"
  grep -Eq "a closed pressure-loaded surface (turned inside out \(enclosed volume -|collapsed \(area )" "$T/p$np.err" ||
    fail "P = 1e12, $np ranks: reason: $(cat "$T/p$np.err")"
  tf=$(sed -n 's/.*step 1 at t=\([^:]*\):.*/\1/p' "$T/p$np.err")
  [ -n "$tf" ] || fail "P = 1e12, $np ranks: no failure time in: $(cat "$T/p$np.err")"
  awk -F, -v tf="$tf" 'NR > 1 { if ($1 > tf * (1 + 1e-5)) { print "row past the last converged state: " $0; exit 1 }; last = $1 }
                       END { if (last < tf * (1 - 1e-5)) { print "last row at " last ", the last converged state at " tf; exit 1 } }' \
    "$T/p$np/history-CENTER.csv" || fail "P = 1e12, $np ranks: history"
done
exit 0
